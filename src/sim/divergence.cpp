#include "tiltsim/sim/divergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"

namespace tiltsim {

namespace {

double cosine_of_max_tilt(const AbortLimits& limits) {
  return std::cos(deg_to_rad(limits.max_tilt_deg));
}

// The first tilt of `tilts` [rad] outside the model's domain (-90, 90) deg, as a failure naming
// `names[i]`; finite tilts assumed. Compared in radians; the degrees computed only on failure.
std::optional<RunFailure> tilt_outside_domain(const RotorVector& tilts, const char* const* names,
                                              double t) {
  if (!(tilts.cwiseAbs().maxCoeff() < kTiltDomain)) {
    for (int i = 0; i < kNumRotors; ++i) {
      if (!(std::abs(tilts[i]) < kTiltDomain)) {
        return RunFailure{t, names[i], rad_to_deg(tilts[i]), kTiltDomainLimit, kTiltDomainDeg};
      }
    }
  }
  return std::nullopt;
}

constexpr const char* kTiltNames[] = {"tilt1_deg", "tilt2_deg", "tilt3_deg", "tilt4_deg"};
static_assert(std::size(kTiltNames) == kNumRotors, "a name for every tilt");

// Squares of the speed and distance limits (an infinite limit stays infinite: off).
struct SquaredLimits {
  double cos_max_tilt;     // [1]
  double max_speed_sq;     // [m^2/s^2]
  double max_distance_sq;  // [m^2]
};

SquaredLimits squared_limits(const AbortLimits& limits) {
  return {cosine_of_max_tilt(limits), limits.max_speed * limits.max_speed,
          limits.max_distance * limits.max_distance};
}

// divergence() with the cosine of limits.max_tilt_deg and the squared limits given.
std::optional<RunFailure> first_offence(const State& s, double t, const AbortLimits& limits,
                                        const SquaredLimits& derived) {
  const double cos_max_tilt = derived.cos_max_tilt;
  // Every component, in the CSV's order and with its column name (a tilt that is not finite in
  // radians is not finite in degrees either).
  static constexpr const char* kNames[] = {
      "x", "y", "z",  "vx", "vy", "vz", "qx",        "qy",        "qz",        "qw",       "p",
      "q", "r", "w1", "w2", "w3", "w4", "tilt1_deg", "tilt2_deg", "tilt3_deg", "tilt4_deg"};
  const double values[] = {
      s.p_WB.x(),
      s.p_WB.y(),
      s.p_WB.z(),
      s.v_WB.x(),
      s.v_WB.y(),
      s.v_WB.z(),
      s.q_WB.x(),
      s.q_WB.y(),
      s.q_WB.z(),
      s.q_WB.w(),
      s.w_WB_B.x(),
      s.w_WB_B.y(),
      s.w_WB_B.z(),
      s.actuators.rotor_speeds[0],
      s.actuators.rotor_speeds[1],
      s.actuators.rotor_speeds[2],
      s.actuators.rotor_speeds[3],
      s.actuators.tilts[0],
      s.actuators.tilts[1],
      s.actuators.tilts[2],
      s.actuators.tilts[3],
  };
  static_assert(std::size(kNames) == std::size(values), "a name for every component");
  // v - v is 0 for a finite v and NaN for an infinite or NaN one, so the sum is 0 exactly when
  // every component is finite: one test per step; the names are looked at only on failure.
  double probe = 0.0;
  for (const double v : values) probe += v - v;
  if (!(probe == 0.0)) {
    for (std::size_t i = 0; i < std::size(values); ++i) {
      if (!std::isfinite(values[i])) return RunFailure{t, kNames[i], values[i], "", 0.0};
    }
  }
  // Tilt from vertical: cos(tilt) = z_W . R_WB z_B = R_WB(2,2) = 1 - 2 (qx^2 + qy^2) for a unit
  // quaternion. Compared as cosines (no acos per step); the angle is computed only on failure.
  // max_tilt_deg = 180 gives cos = -1, which no state goes below: the check is off.
  const double cos_tilt = 1.0 - 2.0 * (s.q_WB.x() * s.q_WB.x() + s.q_WB.y() * s.q_WB.y());
  if (cos_tilt < cos_max_tilt) {
    const double tilt_deg = rad_to_deg(std::acos(std::max(-1.0, cos_tilt)));
    return RunFailure{t, "body_tilt_deg", tilt_deg, "sim.abort.max_tilt_deg", limits.max_tilt_deg};
  }
  static constexpr const char* kRateNames[] = {"p", "q", "r"};
  for (int i = 0; i < 3; ++i) {
    const double rate = s.w_WB_B[i];  // [rad/s]
    if (std::abs(rate) > limits.max_rate) {
      return RunFailure{t, kRateNames[i], rate, "sim.abort.max_rate", limits.max_rate};
    }
  }
  if (s.p_WB.z() < limits.min_altitude) {
    return RunFailure{t, "z", s.p_WB.z(), "sim.abort.min_altitude", limits.min_altitude};
  }
  // A runaway: squared norms against squared limits (no square root unless one is broken).
  if (s.v_WB.squaredNorm() > derived.max_speed_sq) {
    return RunFailure{t, "speed", s.v_WB.stableNorm(), "sim.abort.max_speed", limits.max_speed};
  }
  if (s.p_WB.squaredNorm() > derived.max_distance_sq) {
    return RunFailure{t, "distance", s.p_WB.stableNorm(), "sim.abort.max_distance",
                      limits.max_distance};
  }
  return std::nullopt;
}

}  // namespace

std::optional<RunFailure> divergence(const State& state, double t, const AbortLimits& limits) {
  return first_offence(state, t, limits, squared_limits(limits));
}

AbortCheck::AbortCheck(const AbortLimits& limits)
    : limits_(limits),
      cos_max_tilt_(cosine_of_max_tilt(limits)),
      max_speed_sq_(limits.max_speed * limits.max_speed),
      max_distance_sq_(limits.max_distance * limits.max_distance) {}

std::optional<RunFailure> AbortCheck::check(const State& state, double t) const {
  return first_offence(state, t, limits_, {cos_max_tilt_, max_speed_sq_, max_distance_sq_});
}

namespace {

// The offence of a row that failed check_row's quick test: a value that is not finite (in the
// unit written), else an applied tilt outside the domain, else none (the quick test's sum
// overflowed). Out of line and marked cold, so that the quick test stays a few instructions.
[[gnu::noinline, gnu::cold]] std::optional<RunFailure> row_offence(const ActuatorValues& command,
                                                                   const ActuatorValues& applied,
                                                                   double t) {
  static constexpr const char* kCommandNames[] = {"w1_cmd",        "w2_cmd",        "w3_cmd",
                                                  "w4_cmd",        "tilt1_cmd_deg", "tilt2_cmd_deg",
                                                  "tilt3_cmd_deg", "tilt4_cmd_deg"};
  static constexpr const char* kAppliedNames[] = {
      "w1", "w2", "w3", "w4", "tilt1_deg", "tilt2_deg", "tilt3_deg", "tilt4_deg"};
  static_assert(
      std::size(kCommandNames) == 2 * kNumRotors && std::size(kAppliedNames) == 2 * kNumRotors,
      "a name for every value");
  for (const auto& [values, names] :
       {std::pair{&command, kCommandNames}, std::pair{&applied, kAppliedNames}}) {
    for (int i = 0; i < kNumRotors; ++i) {
      const double w = values->rotor_speeds[i];
      const double tilt = rad_to_deg(values->tilts[i]);
      if (!std::isfinite(w)) return RunFailure{t, names[i], w, "", 0.0};
      if (!std::isfinite(tilt)) return RunFailure{t, names[kNumRotors + i], tilt, "", 0.0};
    }
  }
  // The applied tilts are what the model is evaluated at; a commanded tilt beyond the domain is
  // clamped by tilt_limits_deg when the vehicle has them, and is the applied tilt when not.
  return tilt_outside_domain(applied.tilts, kTiltNames, t);
}

}  // namespace

std::optional<RunFailure> AbortCheck::check_row(const ActuatorValues& command,
                                                const ActuatorValues& applied, double t) const {
  // The common case in a few instructions: the sum of the speeds and the command tilts in degrees
  // (as written: a finite 1e307 rad is inf there) is finite when each is (a sum of finite values
  // may overflow, which only sends a healthy row to row_offence, which then finds nothing), and
  // `inside` holds when every applied tilt is in (-90, 90) deg (false for a NaN).
  const double sum =
      (command.rotor_speeds + applied.rotor_speeds + command.tilts * rad_to_deg(1.0)).sum();
  const bool inside = (applied.tilts.array().abs() < kTiltDomain).all();
  if (sum - sum == 0.0 && inside) return std::nullopt;
  return row_offence(command, applied, t);
}

std::optional<RunFailure> AbortCheck::check_impact(double impact_speed, double t) const {
  if (!(impact_speed > limits_.max_impact_speed)) return std::nullopt;
  return RunFailure{t, "impact_speed", impact_speed, "sim.abort.max_impact_speed",
                    limits_.max_impact_speed};
}

std::string describe(const RunFailure& f) {
  if (f.limit_key.empty()) {
    // fmt prints a NaN's sign bit ("-nan"), which means nothing to the user.
    return fmt::format("{} became non-finite ({})", f.variable,
                       std::isnan(f.value) ? std::string("nan") : fmt::format("{}", f.value));
  }
  if (f.limit_key == kTiltDomainLimit) {
    return fmt::format(
        "{} = {} is outside the model's tilt domain (-{}, {}) deg (at 90 deg the thrust is "
        "horizontal)",
        f.variable, f.value, f.limit, f.limit);
  }
  if (f.limit_key == "sim.abort.min_altitude") {
    return fmt::format("{} = {} is below {} = {}", f.variable, f.value, f.limit_key, f.limit);
  }
  if (f.limit_key == "sim.abort.max_rate") {
    return fmt::format("|{}| = {} exceeds {} = {}", f.variable, std::abs(f.value), f.limit_key,
                       f.limit);
  }
  return fmt::format("{} = {} exceeds {} = {}", f.variable, f.value, f.limit_key, f.limit);
}

}  // namespace tiltsim
