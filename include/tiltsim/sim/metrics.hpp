// Figures of merit of a run, accumulated over every integration step (not only the written rows):
// position tracking, attitude tracking, settling after the last reference change, rotor speeds and
// time at a rotor-speed limit. simulate() feeds a MetricsAccumulator and returns its RunMetrics.
#pragma once

#include <limits>
#include <optional>

#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// The rotor-speed range the actuators enforce: a command outside it is clamped, and a step over
// which any rotor's command is clamped counts as time "at a limit".
struct RotorSpeedLimits {
  double min = 0.0;                                      // [rad/s]
  double max = std::numeric_limits<double>::infinity();  // [rad/s]
};

// The limits of `vehicle`: today only the clamp at 0 of actuators.cpp (a rotor cannot spin
// backwards); the vehicle has no maximum speed yet, so max is +inf. Where a vehicle gains one, it
// is returned here and every metric below uses it.
RotorSpeedLimits rotor_speed_limits(const Vehicle& vehicle);

// Settling after the last reference change. The reference is constant from t_start on: the end of
// the last waypoint segment that moves, or of the last attitude segment that changes, whichever is
// later (0 when nothing changes). The position has settled once |p_WB - r_T| stays within `band`
// until the end of the run: band = max(2 % of the last moving segment's displacement, 1 cm).
struct SettlingSpec {
  double t_start = 0.0;  // [s]
  double step = 0.0;     // [m] |displacement| of the last moving waypoint segment (0 if none)
  double band = 0.01;    // [m]
};
SettlingSpec settling_spec(const Reference& reference);

constexpr double kSettlingBandFraction = 0.02;  // of the step
constexpr double kSettlingBandFloor = 0.01;     // [m]

struct RunMetrics {
  long samples = 0;  // states seen, t = 0 .. t_end
  // Tracking, closed loop only (|p_WB - r_T| and |attitude - hover reference| per Euler angle).
  bool has_reference = false;
  double final_position_error = 0.0;  // [m] at t_end
  double rms_position_error = 0.0;    // [m] over every state
  double max_position_error = 0.0;    // [m]
  double max_position_error_t = 0.0;  // [s]
  EulerAngles max_attitude_error;     // [rad] per axis, wrapped to (-pi, pi] before |.|
  // [rad] the largest rotation angle between the attitude and its reference (R_WB against
  // R_WB(reference.attitude)), in [0, pi]: for law full_pose the schedule to hold, for law paper
  // its hover-attitude reference.
  double max_attitude_angle_error = 0.0;
  // [rad] over every state: sqrt(mean(e_roll^2 + e_pitch^2 + e_yaw^2)) of the wrapped per-axis
  // errors of max_attitude_error (the norm of the Euler-angle error; for small errors the rotation
  // angle of max_attitude_angle_error)
  double rms_attitude_error = 0.0;
  SettlingSpec settling;
  std::optional<double> settling_time;  // [s] after settling.t_start; empty if not settled by t_end
  // Actuators (applied values).
  double max_rotor_speed = 0.0;    // [rad/s] any rotor
  double max_rotor_speed_t = 0.0;  // [s]
  RotorSpeedLimits rotor_limits;
  double time_at_rotor_limit = 0.0;      // [s] steps with any rotor's command clamped, times dt
  double time_at_tilt_limit = 0.0;       // [s] steps with any tilt command clamped, times dt
  double time_at_tilt_rate_limit = 0.0;  // [s] steps with a servo held at its slew limit, times dt
  // The wrench allocation (law full_pose): steps over which it could not give the controller's
  // wrench within the limits, times dt. `tracks_allocation` false: the run has no allocation.
  bool tracks_allocation = false;
  double time_allocation_saturated = 0.0;  // [s]
};

class MetricsAccumulator {
 public:
  // `settling` for closed loop; `dt` [s] is the step over which each applied value is held.
  MetricsAccumulator(double dt, RotorSpeedLimits limits, std::optional<SettlingSpec> settling);

  // The state at `t` with `attitude` = euler_from_quaternion(state.q_WB) (the controller's, so
  // the loop converts the attitude once per step; unused in open loop), the actuator command and
  // the values applied over [t, t + dt) (`held` false for the last state, whose actuators act over
  // no step). `reference` is null in open loop.
  void add(double t, const State& state, const EulerAngles& attitude, const ActuatorValues& command,
           const ActuatorValues& applied, const ReferenceSample* reference, bool held);

  // The tilt limits that bound over the step just started (actuators.hpp); called once per step.
  void add_saturation(const ActuatorSaturation& saturated);
  // Whether the run's commands come from the wrench allocation (before the first add), and, once
  // per step, whether it saturated.
  void track_allocation(bool allocates) { m_.tracks_allocation = allocates; }
  void add_allocation_saturation(bool saturated) {
    if (saturated) ++steps_allocation_saturated_;
  }
  RunMetrics finish() const;

 private:
  double dt_;
  RunMetrics m_;
  double sum_squared_error_ = 0.0;           // [m^2]
  double sum_squared_attitude_error_ = 0.0;  // [rad^2]
  std::optional<double> in_band_since_;      // [s] start of the current stretch inside the band
  long steps_at_limit_ = 0;
  long steps_at_tilt_limit_ = 0;
  long steps_at_tilt_rate_limit_ = 0;
  long steps_allocation_saturated_ = 0;
  // The reference attitude as a quaternion, recomputed only when the reference attitude changes.
  EulerAngles reference_attitude_;
  Eigen::Quaterniond q_W_ref_ = Eigen::Quaterniond::Identity();
  double max_half_angle_sine_squared_ = 0.0;  // max |vec(q_ref^-1 q_WB)|^2 = sin^2(angle / 2)
};

}  // namespace tiltsim
