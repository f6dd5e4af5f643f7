#include "tiltsim/trim/trim_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tiltsim {
namespace {

EulerAngles lerp(const EulerAngles& a, const EulerAngles& b, double u) {
  // As Reference::at interpolates the hover-attitude schedule.
  return {a.roll + u * (b.roll - a.roll), a.pitch + u * (b.pitch - a.pitch),
          a.yaw + u * (b.yaw - a.yaw)};
}

ActuatorValues lerp(const ActuatorValues& a, const ActuatorValues& b, double u) {
  return {a.rotor_speeds + u * (b.rotor_speeds - a.rotor_speeds),
          a.tilts + u * (b.tilts - a.tilts)};
}

std::string deg(double rad) { return fmt::format("{:.6g}", rad_to_deg(rad)); }

// The trim at `attitude`, or TrimScheduleError located at attitude entry `key_index`.
Trim trim_or_throw(const Vehicle& vehicle, const EulerAngles& attitude, const TrimLimits& limits,
                   double t, std::size_t key_index, bool at_key) {
  TrimResult result = solve_trim(vehicle, attitude, limits);
  if (result.trim) return *result.trim;
  const TrimInfeasible& why = *result.infeasible;
  std::string message = fmt::format(
      "no trim at roll {} deg, pitch {} deg ({}), needed by controller.hover = trim: {}",
      deg(attitude.roll), deg(attitude.pitch),
      at_key ? fmt::format("this entry, t = {} s", t)
             : fmt::format("t = {} s, on the ramp from attitude entry {} to this one", t,
                           key_index - 1),
      why.reason);
  if (why.nearest) {
    message += fmt::format("; the nearest attitude that can be held is roll {} deg, pitch {} deg",
                           deg(why.nearest->attitude.roll), deg(why.nearest->attitude.pitch));
  } else {
    message += "; " + why.nearest_reason;
  }
  throw TrimScheduleError(key_index, message);
}

}  // namespace

TrimSchedule::TrimSchedule(const Vehicle& vehicle, const std::vector<AttitudeKey>& keys,
                           const TrimLimits& limits, double max_spacing) {
  assert(!keys.empty() && max_spacing > 0.0);
  nodes_.push_back(
      {keys.front().t,
       trim_or_throw(vehicle, keys.front().attitude, limits, keys.front().t, 0, true).actuators});
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const AttitudeKey& a = keys[k - 1];
    const AttitudeKey& b = keys[k];
    const double span = std::max(std::abs(b.attitude.roll - a.attitude.roll),
                                 std::abs(b.attitude.pitch - a.attitude.pitch));
    const long intervals = std::max(1L, static_cast<long>(std::ceil(span / max_spacing)));
    for (long j = 1; j <= intervals; ++j) {
      const bool at_key = j == intervals;
      const double u = static_cast<double>(j) / static_cast<double>(intervals);
      const double t = at_key ? b.t : a.t + u * (b.t - a.t);
      const EulerAngles attitude = at_key ? b.attitude : lerp(a.attitude, b.attitude, u);
      const Node node{t, trim_or_throw(vehicle, attitude, limits, t, k, at_key).actuators};

      // The interpolation error at the interval's midpoint, against the exact trim there.
      const Node& previous = nodes_.back();
      const double u_mid = (static_cast<double>(j) - 0.5) / static_cast<double>(intervals);
      const double t_mid = a.t + u_mid * (b.t - a.t);
      const EulerAngles attitude_mid = lerp(a.attitude, b.attitude, u_mid);
      const Trim exact = trim_or_throw(vehicle, attitude_mid, limits, t_mid, k, false);
      const ActuatorValues interpolated = lerp(previous.actuators, node.actuators, 0.5);
      error_.rotor_speed = std::max(
          error_.rotor_speed,
          (interpolated.rotor_speeds - exact.actuators.rotor_speeds).cwiseAbs().maxCoeff());
      error_.tilt =
          std::max(error_.tilt, (interpolated.tilts - exact.actuators.tilts).cwiseAbs().maxCoeff());
      error_.relative_residual =
          std::max(error_.relative_residual,
                   evaluate_trim(vehicle, attitude_mid, interpolated).relative_residual);
      nodes_.push_back(node);
    }
  }
}

ActuatorValues TrimSchedule::at(double t) const {
  // The last node whose t <= `t`; held before the first and after the last.
  const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                                   [](double time, const Node& n) { return time < n.t; });
  if (it == nodes_.begin()) return nodes_.front().actuators;
  if (it == nodes_.end()) return nodes_.back().actuators;
  const Node& a = *std::prev(it);
  const Node& b = *it;
  return lerp(a.actuators, b.actuators, (t - a.t) / (b.t - a.t));
}

}  // namespace tiltsim
