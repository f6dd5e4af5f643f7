#include "tiltsim/model/actuators.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tiltsim {
namespace {

bool motor_ideal(const ActuatorParams& p) { return !(p.motor_time_constant > 0.0); }
bool servo_ideal(const ActuatorParams& p) { return !(p.servo_time_constant > 0.0); }
bool servo_slew_limited(const ActuatorParams& p) { return p.max_tilt_rate < ActuatorParams::kNone; }

}  // namespace

ActuatorValues apply_actuators(const ActuatorValues& command) {
  ActuatorValues applied = command;
  applied.rotor_speeds = command.rotor_speeds.cwiseMax(0.0);
  return applied;
}

ActuatorDrive actuator_drive(const ActuatorParams& p, const ActuatorValues& command,
                             const ActuatorValues& actual, double dt) {
  ActuatorDrive d;
  // Clamp into the limits (Eq. (F12)); with the defaults only speeds below 0 are changed.
  d.target.rotor_speeds =
      command.rotor_speeds.cwiseMax(p.min_rotor_speed).cwiseMin(p.max_rotor_speed);
  d.target.tilts = command.tilts.cwiseMax(p.min_tilt).cwiseMin(p.max_tilt);
  d.saturated.rotor_speed = (command.rotor_speeds.array() < p.min_rotor_speed).any() ||
                            (command.rotor_speeds.array() > p.max_rotor_speed).any();
  d.saturated.tilt =
      (command.tilts.array() < p.min_tilt).any() || (command.tilts.array() > p.max_tilt).any();
  if (!servo_slew_limited(p)) return d;
  const double rate = p.max_tilt_rate;
  for (int i = 0; i < kNumRotors; ++i) {
    const double gap = d.target.tilts[i] - actual.tilts[i];
    // The rate the servo asks for: a lag's (F11), or the whole gap within the step when ideal.
    const double wanted = servo_ideal(p) ? gap / dt : gap / p.servo_time_constant;
    if (std::abs(wanted) > rate) d.saturated.tilt_rate = true;
    if (servo_ideal(p)) d.tilt_slope[i] = std::clamp(wanted, -rate, rate);
  }
  return d;
}

ActuatorValues actuators_at_step_start(const ActuatorParams& p, const ActuatorValues& actual,
                                       const ActuatorDrive& drive) {
  ActuatorValues a = actual;
  if (motor_ideal(p)) a.rotor_speeds = drive.target.rotor_speeds;
  if (servo_ideal(p) && !servo_slew_limited(p)) a.tilts = drive.target.tilts;
  return a;
}

void settle_actuators(const ActuatorParams& p, const ActuatorDrive& drive, ActuatorValues& actual) {
  if (!(servo_ideal(p) && servo_slew_limited(p))) return;
  for (int i = 0; i < kNumRotors; ++i) {
    // The slope was not clamped: the ramp covered the whole gap within this step.
    if (std::abs(drive.tilt_slope[i]) < p.max_tilt_rate) actual.tilts[i] = drive.target.tilts[i];
  }
}

bool actuators_held_over_step(const ActuatorParams& p) {
  return motor_ideal(p) && servo_ideal(p) && !servo_slew_limited(p);
}

ActuatorRates actuator_rates(const ActuatorParams& p, const ActuatorValues& actual,
                             const ActuatorDrive& drive) {
  ActuatorRates r;
  if (!motor_ideal(p)) {
    // Eq. (F10).
    r.rotor_accelerations =
        (drive.target.rotor_speeds - actual.rotor_speeds) / p.motor_time_constant;
  }
  if (!servo_ideal(p)) {
    // Eq. (F11).
    r.tilt_rates = (drive.target.tilts - actual.tilts) / p.servo_time_constant;
    if (servo_slew_limited(p))
      r.tilt_rates = r.tilt_rates.cwiseMax(-p.max_tilt_rate).cwiseMin(p.max_tilt_rate);
  } else if (servo_slew_limited(p)) {
    r.tilt_rates = drive.tilt_slope;
  }
  return r;
}

}  // namespace tiltsim
