#include "tiltsim/sim/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "tiltsim/sim/time_grid.hpp"

namespace tiltsim {
namespace {

// The rotation angle a from sin^2(a / 2): a = 2 asin(|vec|), |vec| clamped to 1 against the
// rounding of a unit quaternion.
double half_angle_sine_squared_to_angle(double s2) {
  return 2.0 * std::asin(std::min(1.0, std::sqrt(s2)));
}

}  // namespace

RotorSpeedLimits rotor_speed_limits(const Vehicle& vehicle) {
  // The clamp of actuators.cpp: vehicle key rotor_speed_limits (default [0, inf)).
  return RotorSpeedLimits{vehicle.actuators.min_rotor_speed, vehicle.actuators.max_rotor_speed};
}

SettlingSpec settling_spec(const Reference& reference) {
  SettlingSpec spec;
  const std::vector<Waypoint>& w = reference.waypoints();
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double displacement = (w[i].position - w[i - 1].position).norm();
    if (displacement > 0.0) {
      spec.t_start = w[i].t;
      spec.step = displacement;
    }
  }
  const std::vector<AttitudeKey>& a = reference.attitude();
  for (std::size_t i = 1; i < a.size(); ++i) {
    const bool changes = a[i].attitude.roll != a[i - 1].attitude.roll ||
                         a[i].attitude.pitch != a[i - 1].attitude.pitch ||
                         a[i].attitude.yaw != a[i - 1].attitude.yaw;
    if (changes) spec.t_start = std::max(spec.t_start, a[i].t);
  }
  spec.band = std::max(kSettlingBandFraction * spec.step, kSettlingBandFloor);
  return spec;
}

MetricsAccumulator::MetricsAccumulator(double dt, RotorSpeedLimits limits,
                                       std::optional<SettlingSpec> settling)
    : dt_(dt) {
  m_.rotor_limits = limits;
  m_.has_reference = settling.has_value();
  if (settling) m_.settling = *settling;
}

void MetricsAccumulator::add(double t, const State& state, const EulerAngles& attitude,
                             const ActuatorValues& command, const ActuatorValues& applied,
                             const ReferenceSample* reference, bool held) {
  ++m_.samples;
  if (reference != nullptr) {
    const double error = (state.p_WB - reference->p).norm();
    m_.final_position_error = error;
    sum_squared_error_ += error * error;
    if (error > m_.max_position_error) {
      m_.max_position_error = error;
      m_.max_position_error_t = t;
    }
    const double e_roll = wrap_angle(attitude.roll - reference->attitude.roll);
    const double e_pitch = wrap_angle(attitude.pitch - reference->attitude.pitch);
    const double e_yaw = wrap_angle(attitude.yaw - reference->attitude.yaw);
    EulerAngles& e = m_.max_attitude_error;
    e.roll = std::max(e.roll, std::abs(e_roll));
    e.pitch = std::max(e.pitch, std::abs(e_pitch));
    e.yaw = std::max(e.yaw, std::abs(e_yaw));
    sum_squared_attitude_error_ += e_roll * e_roll + e_pitch * e_pitch + e_yaw * e_yaw;
    // The rotation angle a between R_WB and the reference: the error quaternion q_ref^-1 q_WB has
    // |vec| = sin(a / 2), increasing in a on [0, pi], so its maximum gives the largest angle.
    const EulerAngles& r = reference->attitude;
    if (r.roll != reference_attitude_.roll || r.pitch != reference_attitude_.pitch ||
        r.yaw != reference_attitude_.yaw) {
      reference_attitude_ = r;
      q_W_ref_ = quaternion_from_euler(r);
    }
    const double s2 = (q_W_ref_.conjugate() * state.q_WB).vec().squaredNorm();
    max_half_angle_sine_squared_ = std::max(max_half_angle_sine_squared_, s2);
    if (t >= m_.settling.t_start) {
      if (error > m_.settling.band) {
        in_band_since_.reset();
      } else if (!in_band_since_) {
        in_band_since_ = t;
      }
    }
  }
  const double fastest = applied.rotor_speeds.maxCoeff();
  if (fastest > m_.max_rotor_speed || m_.samples == 1) {
    m_.max_rotor_speed = fastest;
    m_.max_rotor_speed_t = t;
  }
  if (held) {
    const RotorSpeedLimits& limits = m_.rotor_limits;
    const bool clamped = (command.rotor_speeds.array() < limits.min).any() ||
                         (command.rotor_speeds.array() > limits.max).any();
    if (clamped) ++steps_at_limit_;
  }
}

void MetricsAccumulator::add_saturation(const ActuatorSaturation& saturated) {
  if (saturated.tilt) ++steps_at_tilt_limit_;
  if (saturated.tilt_rate) ++steps_at_tilt_rate_limit_;
}

RunMetrics MetricsAccumulator::finish() const {
  RunMetrics out = m_;
  if (m_.has_reference && m_.samples > 0) {
    out.rms_position_error = std::sqrt(sum_squared_error_ / static_cast<double>(m_.samples));
    out.rms_attitude_error =
        std::sqrt(sum_squared_attitude_error_ / static_cast<double>(m_.samples));
    if (in_band_since_) out.settling_time = *in_band_since_ - m_.settling.t_start;
    // a = 2 asin(|vec|), |vec| clamped to 1 against the rounding of a unit quaternion.
    out.max_attitude_angle_error = half_angle_sine_squared_to_angle(max_half_angle_sine_squared_);
  }
  out.time_at_rotor_limit =
      TimeGrid(dt_, steps_at_limit_).time(steps_at_limit_);  // k dt, exact for dt = 1/n
  out.time_at_tilt_limit = TimeGrid(dt_, steps_at_tilt_limit_).time(steps_at_tilt_limit_);
  out.time_at_tilt_rate_limit =
      TimeGrid(dt_, steps_at_tilt_rate_limit_).time(steps_at_tilt_rate_limit_);
  out.time_allocation_saturated =
      TimeGrid(dt_, steps_allocation_saturated_).time(steps_allocation_saturated_);
  return out;
}

}  // namespace tiltsim
