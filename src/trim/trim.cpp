#include "tiltsim/trim/trim.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/trim/trim_equations.hpp"

namespace tiltsim {
namespace {

constexpr double kFirstRayStep = 0.125;
constexpr double kLargestRayStep = 0.25;

std::string deg(double rad) { return fmt::format("{:.6g}", rad_to_deg(rad)); }

// A limit the unconstrained equilibrium breaks.
struct Violation {
  TrimFailure failure;
  std::string text;
};

// Every limit `u` breaks, the first kind found first; nullopt when it respects them all.
std::optional<Violation> check_limits(const Vehicle& vehicle, const TrimUnknowns& u,
                                      const TrimLimits& limits) {
  std::vector<std::string> texts;
  std::optional<TrimFailure> first;
  auto add = [&](TrimFailure failure, std::string text) {
    if (!first) first = failure;
    texts.push_back(std::move(text));
  };
  const RotorVector tilts = pair_tilts(u.tilt_1, u.tilt_2);
  for (int i = 0; i < kNumRotors; ++i) {
    const double t = tilts[i];
    const bool in_domain = t > -kTiltDomain && t < kTiltDomain;
    if (!in_domain || t < limits.tilt_min || t > limits.tilt_max) {
      add(TrimFailure::kTiltLimit,
          fmt::format("tilt limit: rotor {} needs a tilt of {} deg, outside [{}, {}] deg{}", i + 1,
                      deg(t), deg(std::max(limits.tilt_min, -kTiltDomain)),
                      deg(std::min(limits.tilt_max, kTiltDomain)),
                      in_domain ? "" : " (at +-90 deg the thrust is horizontal)"));
    }
  }
  for (int i = 0; i < kNumRotors; ++i) {
    const double T = u.thrusts[i];
    if (T < 0.0) {
      add(TrimFailure::kSpeedLimit,
          fmt::format("speed limit: rotor {} needs w^2 = {:.6g} (rad/s)^2 < 0 (a thrust of {:.6g} "
                      "N): the thrust difference within pair {} that balances the pair's reaction "
                      "torques exceeds the pair's total thrust",
                      i + 1, T / vehicle.thrust_coefficient, T, i % 2 == 0 ? "1-3" : "2-4"));
      continue;
    }
    const double w = std::sqrt(T / vehicle.thrust_coefficient);
    if (w < limits.speed_min || w > limits.speed_max) {
      add(TrimFailure::kSpeedLimit,
          fmt::format("speed limit: rotor {} needs w = {:.6g} rad/s, outside [{}, {}] rad/s", i + 1,
                      w, limits.speed_min, limits.speed_max));
    }
  }
  if (!first) return std::nullopt;
  std::string text = texts.front();
  for (std::size_t k = 1; k < texts.size(); ++k) text += "; " + texts[k];
  return Violation{*first, text};
}

// The ray from level hover to the requested attitude, (s roll, s pitch, yaw) for s in [0, 1],
// and the equilibria on it.
class Ray {
 public:
  Ray(const Vehicle& vehicle, const EulerAngles& target, double resolution)
      : vehicle_(vehicle), target_(target), resolution_(resolution) {
    if (!free_split()) {
      const TrimEquations level(vehicle_, at(0.0));
      level_det_sign_ = std::copysign(1.0, level.jacobian(level_trim()).determinant());
    }
  }

  EulerAngles at(double s) const { return {s * target_.roll, s * target_.pitch, target_.yaw}; }

  // Km = 0: the thrust split between the pairs is free.
  bool free_split() const { return vehicle_.torque_coefficient == 0.0; }

  // Level hover: four equal thrusts m g / 4, no tilt; exact for any Km (the reaction torques
  // cancel in pairs about e_z).
  TrimUnknowns level_trim() const {
    TrimUnknowns u;
    u.thrusts.setConstant(0.25 * vehicle_.mass * vehicle_.gravity);
    return u;
  }

  // The equilibrium at s on the branch connected to level hover, from `guess`. Km > 0: a root of
  // the trim equations whose Jacobian determinant has level hover's sign (a fold of the family,
  // where two branches meet, flips it, so a root on the far branch is refused). Km = 0: the
  // equal-speed member, in closed form.
  std::optional<TrimUnknowns> solve(double s, const TrimUnknowns& guess) const {
    if (free_split()) return equal_speed_trim(vehicle_, at(s));
    const TrimEquations equations(vehicle_, at(s));
    const std::optional<TrimUnknowns> root = equations.solve(guess);
    if (!root) return std::nullopt;
    const double det = equations.jacobian(*root).determinant();
    if (!(std::copysign(1.0, det) == level_det_sign_) || det == 0.0) return std::nullopt;
    return root;
  }

  // Why a step was refused.
  struct Refusal {
    std::optional<Violation> violation;  // set: a limit; unset: no equilibrium found
  };
  using Accept = std::function<std::optional<Refusal>(double s, const TrimUnknowns&)>;

  struct Walk {
    double s = 0.0;               // furthest s reached
    TrimUnknowns x;               // the equilibrium there
    bool reached = false;         // s == 1
    std::optional<Refusal> stop;  // why it could go no further (when !reached)
  };

  // Continuation from level hover towards s = 1: each step starts the solver from the last
  // equilibrium; a refused step (no root on the branch, or `accept` refuses it) is halved, until
  // it is below the resolution. So the walk ends at s = 1 or within the resolution of where the
  // branch folds or a limit binds, whichever comes first. This assumes what can be held along the
  // ray is an interval [0, s_max]: docs/trim.md shows the envelope is star-shaped about level
  // hover for this geometry.
  Walk walk(const Accept& accept) const { return walk_from(0.0, level_trim(), accept); }

  // The same from an equilibrium `x` at `s`.
  Walk walk_from(double s0, const TrimUnknowns& x0, const Accept& accept) const {
    Walk w;
    w.s = s0;
    w.x = x0;
    double step = kFirstRayStep;
    while (step >= resolution_) {
      const double s = std::min(1.0, w.s + step);
      const std::optional<TrimUnknowns> x = solve(s, w.x);
      std::optional<Refusal> refusal;
      if (!x) {
        refusal = Refusal{};
      } else {
        refusal = accept(s, *x);
      }
      if (refusal) {
        w.stop = refusal;
        step *= 0.5;
        continue;
      }
      w.s = s;
      w.x = *x;
      if (s == 1.0) {
        w.reached = true;
        w.stop.reset();
        return w;
      }
      step = std::min(2.0 * step, kLargestRayStep);
    }
    return w;
  }

 private:
  const Vehicle& vehicle_;
  EulerAngles target_;
  double resolution_;  // [-] smallest step in s
  double level_det_sign_ = 1.0;
};

// The Trim for unknowns that respect the limits; nullopt if its residual, evaluated at the rotor
// speeds with rotor_wrench_B, is not at rounding level.
std::optional<Trim> make_trim(const Vehicle& vehicle, const EulerAngles& attitude,
                              const TrimUnknowns& u, bool unique) {
  Trim trim = evaluate_trim(vehicle, attitude, actuators_from_unknowns(vehicle, u));
  if (!(trim.relative_residual <= kTrimResidualTolerance)) return std::nullopt;
  trim.unique = unique;
  return trim;
}

// Angle between the body z axis and the thrust direction the force balance at `attitude` needs,
// R_WB^T e_z: acos(cos(roll) cos(pitch)).
double thrust_angle_from_body_z(const EulerAngles& attitude) {
  return std::acos(std::clamp(std::cos(attitude.roll) * std::cos(attitude.pitch), -1.0, 1.0));
}

std::string no_equilibrium_text(const EulerAngles& target, const EulerAngles& fold) {
  return fmt::format(
      "no equilibrium: the force balance cannot be met with the torques balanced. Holding roll {} "
      "deg, pitch {} deg needs the total thrust at {} deg from body z; with the roll, pitch and "
      "yaw torques balanced (the rotor reaction torques on the tilted axes included) the trim "
      "from level hover in this direction turns it at most {} deg from body z, at roll {} deg, "
      "pitch {} deg, where the family of trims folds back",
      deg(target.roll), deg(target.pitch), deg(thrust_angle_from_body_z(target)),
      deg(thrust_angle_from_body_z(fold)), deg(fold.roll), deg(fold.pitch));
}

}  // namespace

Trim evaluate_trim(const Vehicle& vehicle, const EulerAngles& attitude,
                   const ActuatorValues& actuators) {
  // docs/trim.md Eq. (T1), with the dynamics' own wrench (docs/model.md Eq. (M7)).
  const Wrench w = rotor_wrench_B(vehicle, actuators.rotor_speeds, actuators.tilts);
  const double weight = vehicle.mass * vehicle.gravity;
  Trim trim;
  trim.attitude = attitude;
  trim.actuators = actuators;
  trim.residual_force_W = rotation_from_euler(attitude) * w.f_B - Eigen::Vector3d(0.0, 0.0, weight);
  trim.residual_torque_B = w.tau_B;
  trim.relative_residual = std::max(trim.residual_force_W.norm() / weight,
                                    trim.residual_torque_B.norm() / (weight * vehicle.arm_length));
  if (!std::isfinite(trim.relative_residual)) {
    trim.relative_residual = std::numeric_limits<double>::infinity();
  }
  return trim;
}

TrimLimits trim_limits(const Vehicle& vehicle) {
  const ActuatorParams& a = vehicle.actuators;
  TrimLimits limits;
  limits.tilt_min = std::max(limits.tilt_min, a.min_tilt);
  limits.tilt_max = std::min(limits.tilt_max, a.max_tilt);
  limits.speed_min = std::max(limits.speed_min, a.min_rotor_speed);
  limits.speed_max = std::min(limits.speed_max, a.max_rotor_speed);
  return limits;
}

TrimResult solve_trim(const Vehicle& vehicle, const EulerAngles& attitude, const TrimLimits& limits,
                      const TrimSearch& search) {
  const Ray ray(vehicle, attitude, search.ray_resolution);
  const bool unique = !ray.free_split();
  const Ray::Accept within_limits = [&](double s,
                                        const TrimUnknowns& u) -> std::optional<Ray::Refusal> {
    if (auto v = check_limits(vehicle, u, limits)) return Ray::Refusal{std::move(v)};
    if (!make_trim(vehicle, ray.at(s), u, unique)) return Ray::Refusal{};
    return std::nullopt;
  };
  TrimResult result;

  // 1. From the theorems' guess (Eq. (14), (21)): the common case, a few solver iterations.
  const std::optional<TrimUnknowns> direct =
      ray.solve(1.0, unknowns_from_actuators(vehicle, theorem_hover(vehicle, attitude)));
  if (direct && !within_limits(1.0, *direct)) {
    result.trim = make_trim(vehicle, attitude, *direct, unique);
    return result;
  }

  // 2. Otherwise walk the ray from level hover within the limits. Where the walk stops is the
  //    nearest attitude that can be held; why it stops is what binds there.
  TrimInfeasible infeasible;
  Ray::Walk held;  // starts at level hover
  held.x = ray.level_trim();
  if (auto refused = within_limits(0.0, held.x)) {
    infeasible.nearest_reason =
        refused->violation ? "not even level hover can be held: " + refused->violation->text
                           : "not even level hover can be held";
  } else {
    held = ray.walk(within_limits);
    if (held.reached) {
      result.trim = make_trim(vehicle, attitude, held.x, unique);
      return result;
    }
    infeasible.nearest = make_trim(vehicle, ray.at(held.s), held.x, unique);
    infeasible.nearest_reason = held.stop && held.stop->violation
                                    ? held.stop->violation->text
                                    : "beyond it the family of trims folds back (no equilibrium)";
  }

  // 3. Why the attitude itself cannot be held: an equilibrium that breaks a limit, or none. If
  //    the walk stopped at a limit, it goes on from there without limits, to s = 1 or the fold.
  std::optional<TrimUnknowns> x = direct;
  std::optional<EulerAngles> fold;
  if (!x) {
    Ray::Walk beyond = held;
    if (!held.stop || held.stop->violation) {
      beyond = ray.walk_from(held.s, held.x, [](double, const TrimUnknowns&) {
        return std::optional<Ray::Refusal>();
      });
    }
    if (beyond.reached) {
      x = beyond.x;
    } else {
      fold = ray.at(beyond.s);
    }
  }
  const std::optional<Violation> violation = x ? check_limits(vehicle, *x, limits) : std::nullopt;
  if (violation) {
    infeasible.failure = violation->failure;
    infeasible.reason = violation->text;
  } else if (fold) {
    infeasible.failure = TrimFailure::kNoEquilibrium;
    infeasible.reason = no_equilibrium_text(attitude, *fold);
  } else {
    // A root whose residual at the rotor speeds is not at rounding level: never returned.
    infeasible.failure = TrimFailure::kNoEquilibrium;
    infeasible.reason = "no equilibrium: the solver's root does not meet the residual tolerance";
  }
  result.infeasible = std::move(infeasible);
  return result;
}

}  // namespace tiltsim
