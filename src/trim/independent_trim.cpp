#include "tiltsim/trim/independent_trim.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/wrench_allocation.hpp"

namespace tiltsim {
namespace {

std::string deg(double rad) { return fmt::format("{:.6g}", rad_to_deg(rad)); }

// `vehicle` with the trim limits as its actuator limits (what the allocator respects).
Vehicle limited(const Vehicle& vehicle, const TrimLimits& limits) {
  Vehicle v = vehicle;
  v.actuators.min_tilt = limits.tilt_min;
  v.actuators.max_tilt = limits.tilt_max;
  v.actuators.min_rotor_speed = limits.speed_min;
  v.actuators.max_rotor_speed = limits.speed_max;
  return v;
}

// The rest wrench at `attitude`: f_B = R_WB^T (0, 0, m g), tau_B = 0 (docs/trim.md Eq. (T7)).
Wrench rest_wrench(const Vehicle& vehicle, const EulerAngles& attitude) {
  Wrench w;
  w.f_B = rotation_from_euler(attitude).transpose() *
          Eigen::Vector3d(0.0, 0.0, vehicle.mass * vehicle.gravity);
  return w;
}

// A Trim at `attitude` when the allocation holds it exactly within the limits.
std::optional<Trim> hold(const Vehicle& vehicle, const WrenchAllocator& allocator,
                         const EulerAngles& attitude) {
  const AllocationResult r =
      allocator.allocate(rest_wrench(vehicle, attitude), RotorVector::Zero());
  if (r.saturated) return std::nullopt;
  Trim trim = evaluate_trim(vehicle, attitude, r.command);
  if (!(trim.relative_residual <= kTrimResidualTolerance)) return std::nullopt;
  trim.unique = false;
  return trim;
}

// What the limits refuse at `attitude`: the minimum-norm equilibrium's violations, and which kind
// of limit binds (the equilibrium exists with the tilt limits lifted: speed; with the speed limits
// lifted: tilt).
struct Refusal {
  TrimFailure failure = TrimFailure::kNoEquilibrium;
  std::string text;
};

Refusal refusal(const Vehicle& vehicle, const TrimLimits& limits, const EulerAngles& attitude) {
  TrimLimits no_tilt = limits;
  no_tilt.tilt_min = -kTiltDomain;
  no_tilt.tilt_max = kTiltDomain;
  TrimLimits no_speed = limits;
  no_speed.speed_min = 0.0;
  no_speed.speed_max = std::numeric_limits<double>::infinity();
  const bool without_tilt =
      hold(vehicle, WrenchAllocator(limited(vehicle, no_tilt)), attitude).has_value();
  const bool without_speed =
      hold(vehicle, WrenchAllocator(limited(vehicle, no_speed)), attitude).has_value();
  const bool without_both =
      hold(vehicle, WrenchAllocator(limited(vehicle, TrimLimits{})), attitude).has_value();

  // The minimum-norm equilibrium, Eq. (C4): its speeds and tilts, to say what it would need.
  const WrenchAllocator free(limited(vehicle, TrimLimits{}));
  const AllocationResult r = free.allocate(rest_wrench(vehicle, attitude), RotorVector::Zero());
  std::vector<std::string> needs;
  for (int i = 0; i < kNumRotors; ++i) {
    const double t = r.command.tilts[i], w = r.command.rotor_speeds[i];
    if (t < limits.tilt_min || t > limits.tilt_max) {
      needs.push_back(fmt::format("rotor {} a tilt of {} deg", i + 1, deg(t)));
    }
    if (w < limits.speed_min || w > limits.speed_max) {
      needs.push_back(fmt::format("rotor {} w = {:.6g} rad/s", i + 1, w));
    }
  }
  std::string need_text;
  for (const std::string& n : needs) need_text += (need_text.empty() ? "" : ", ") + n;
  const std::string limits_text =
      fmt::format("tilts in [{}, {}] deg, rotor speeds in [{}, {}] rad/s",
                  deg(std::max(limits.tilt_min, -kTiltDomain)),
                  deg(std::min(limits.tilt_max, kTiltDomain)), limits.speed_min, limits.speed_max);
  const std::string plane_text = fmt::format(
      "no point of the plane of equilibria (four independent tilts) is within {}{}", limits_text,
      need_text.empty() ? "" : "; the minimum-norm one needs " + need_text);

  Refusal out;
  if (!without_both) {
    out.failure = TrimFailure::kNoEquilibrium;
    out.text =
        "no equilibrium: not even with the limits lifted (tilts within +-90 deg) can the "
        "rotors balance the weight with zero torque at this attitude";
  } else if (without_tilt && !without_speed) {
    out.failure = TrimFailure::kTiltLimit;
    out.text = "tilt limit: " + plane_text;
  } else if (without_speed && !without_tilt) {
    out.failure = TrimFailure::kSpeedLimit;
    out.text = "speed limit: " + plane_text;
  } else {
    // Either limit alone can be met (or neither): both bind together; the tilt is named first.
    out.failure = TrimFailure::kTiltLimit;
    out.text = "tilt and speed limits together: " + plane_text;
  }
  return out;
}

}  // namespace

std::optional<TiltCoupling> tilt_coupling_from_name(std::string_view name) {
  return enum_from_name(kTiltCouplingNames, name);
}

TrimResult solve_independent_trim(const Vehicle& vehicle, const EulerAngles& attitude,
                                  const TrimLimits& limits, const TrimSearch& search) {
  const WrenchAllocator allocator(limited(vehicle, limits));
  TrimResult result;
  if (std::optional<Trim> trim = hold(vehicle, allocator, attitude)) {
    result.trim = std::move(trim);
    return result;
  }
  TrimInfeasible infeasible;
  const Refusal why = refusal(vehicle, limits, attitude);
  infeasible.failure = why.failure;
  infeasible.reason = why.text;

  // The nearest attitude on the ray from level hover: bisection on s (the attitudes that can be
  // held along the ray form an interval [0, s_max], docs/trim.md).
  auto at = [&](double s) {
    return EulerAngles{s * attitude.roll, s * attitude.pitch, attitude.yaw};
  };
  std::optional<Trim> lo_trim = hold(vehicle, allocator, at(0.0));
  if (!lo_trim) {
    infeasible.nearest_reason =
        "not even level hover can be held: " + refusal(vehicle, limits, at(0.0)).text;
  } else {
    double lo = 0.0, hi = 1.0;
    while (hi - lo > search.ray_resolution) {
      const double mid = 0.5 * (lo + hi);
      if (std::optional<Trim> t = hold(vehicle, allocator, at(mid))) {
        lo = mid;
        lo_trim = std::move(t);
      } else {
        hi = mid;
      }
    }
    infeasible.nearest = std::move(lo_trim);
    infeasible.nearest_reason = refusal(vehicle, limits, at(hi)).text;
  }
  result.infeasible = std::move(infeasible);
  return result;
}

TrimResult solve_trim(const Vehicle& vehicle, const EulerAngles& attitude, const TrimLimits& limits,
                      const TrimSearch& search, TiltCoupling coupling) {
  if (coupling == TiltCoupling::kIndependent) {
    return solve_independent_trim(vehicle, attitude, limits, search);
  }
  return solve_trim(vehicle, attitude, limits, search);
}

}  // namespace tiltsim
