// Actuator stage: turns commanded rotor speeds and tilts into the actual values that act on the
// body. docs/model.md, "Actuators", Eq. (F10)-(F13).
//
// Per step [t, t+dt) the command is held (zero-order hold) and clamped into the limits
// (actuator_drive). Each channel then follows it:
//   motor, ideal (tau_m = 0):  w = w_target over the step
//   motor, lag:                w_dot = (w_target - w) / tau_m                        Eq. (F10)
//   servo, ideal, no slew limit: theta = theta_target over the step
//   servo, ideal, slew limit:  theta ramps at s = clamp((theta_target - theta_k) / dt, +-rate),
//                              held over the step; it lands exactly on a target within reach
//   servo, lag:                theta_dot = clamp((theta_target - theta) / tau_s, +-rate) Eq. (F11)
// Lagged and ramping channels are part of the State (State::actuators) and are integrated with it
// by the same integrator; ideal channels take their value at the start of each step.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tiltsim/core/state.hpp"
#include "tiltsim/model/actuator_params.hpp"

namespace tiltsim {

// The paper's ideal actuators: applied = commanded, with speeds clamped at 0.
ActuatorValues apply_actuators(const ActuatorValues& command);

// Which limits bind over one step.
struct ActuatorSaturation {
  bool rotor_speed = false;  // a rotor-speed command lay outside rotor_speed_limits
  bool tilt = false;         // a tilt command lay outside tilt_limits_deg
  bool tilt_rate = false;    // a servo was held at tilt_rate_limit_deg_s
};

// What the actuators follow over one step, fixed at its start.
struct ActuatorDrive {
  ActuatorValues target;  // the command clamped into the limits [rad/s], [rad]
  RotorVector tilt_slope = RotorVector::Zero();  // [rad/s] ramp of an ideal, slew-limited servo
  ActuatorSaturation saturated;
};

// The drive for a step of length `dt` [s] from the actual values `actual`.
ActuatorDrive actuator_drive(const ActuatorParams& params, const ActuatorValues& command,
                             const ActuatorValues& actual, double dt);

// The actual values at the start of the step: ideal channels jump to their target.
ActuatorValues actuators_at_step_start(const ActuatorParams& params, const ActuatorValues& actual,
                                       const ActuatorDrive& drive);

// After the step: an ideal slew-limited servo whose target was within reach lands on it exactly
// (removing the rounding of actual + dt * slope).
void settle_actuators(const ActuatorParams& params, const ActuatorDrive& drive,
                      ActuatorValues& actual);

// True when the actual values are constant over every step: ideal motors, and ideal servos
// without a slew limit (their rates are then zero at every point inside the step).
bool actuators_held_over_step(const ActuatorParams& params);

// Rates of the actual values at a point inside the step.
struct ActuatorRates {
  RotorVector rotor_accelerations = RotorVector::Zero();  // [rad/s^2] w_dot_i
  RotorVector tilt_rates = RotorVector::Zero();           // [rad/s] theta_dot_i
};

ActuatorRates actuator_rates(const ActuatorParams& params, const ActuatorValues& actual,
                             const ActuatorDrive& drive);

}  // namespace tiltsim
