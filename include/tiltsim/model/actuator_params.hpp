// Parameters of the actuator models: rotor-speed limits and motor lag, tilt limits, servo slew
// rate and lag, rotor inertia. Each defaults to the paper's ideal actuators (no limit, no lag, no
// rotor inertia); the only limit always enforced is that a rotor cannot spin backwards.
// Vehicle keys: rotor_speed_limits, motor_time_constant, tilt_limits_deg, tilt_rate_limit_deg_s,
// servo_time_constant, rotor_inertia. docs/model.md, "Actuators".
#pragma once

#include <limits>

namespace tiltsim {

struct ActuatorParams {
  static constexpr double kNone = std::numeric_limits<double>::infinity();

  double min_rotor_speed = 0.0;      // [rad/s] rotor_speed_limits[0]; commands are clamped
  double max_rotor_speed = kNone;    // [rad/s] rotor_speed_limits[1]
  double motor_time_constant = 0.0;  // [s] first-order lag, command -> actual speed; 0 = ideal
  double min_tilt = -kNone;          // [rad] tilt_limits_deg[0]; commands are clamped
  double max_tilt = kNone;           // [rad] tilt_limits_deg[1]
  double max_tilt_rate = kNone;      // [rad/s] servo slew-rate limit; kNone = none
  double servo_time_constant = 0.0;  // [s] first-order lag, command -> actual tilt; 0 = ideal
  double rotor_inertia = 0.0;        // [kg m^2] Jr, each rotor about its spin axis; 0 = none
};

// True when any actuator differs from the paper's ideal one in what reaches the rotors (a limit,
// a lag or a slew rate): then commanded and actual values can differ.
inline bool actuator_model_active(const ActuatorParams& a) {
  return a.min_rotor_speed > 0.0 || a.max_rotor_speed < ActuatorParams::kNone ||
         a.motor_time_constant > 0.0 || a.min_tilt > -ActuatorParams::kNone ||
         a.max_tilt < ActuatorParams::kNone || a.max_tilt_rate < ActuatorParams::kNone ||
         a.servo_time_constant > 0.0;
}

}  // namespace tiltsim
