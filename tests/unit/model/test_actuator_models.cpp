// Actuator stage (actuators.hpp): limits, lags, slew rate.
#include <catch2/catch.hpp>
#include <cmath>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/actuators.hpp"

using namespace tiltsim;

TEST_CASE("default actuators are the paper's ideal ones: clamp at 0, nothing else", "[actuators]") {
  const ActuatorParams ideal;
  CHECK_FALSE(actuator_model_active(ideal));
  ActuatorValues command;
  command.rotor_speeds = {-5.0, 0.0, 700.0, 1e4};
  command.tilts = {-1.4, 0.0, 0.3, 1.5};
  const ActuatorValues previous;  // zero
  const ActuatorDrive d = actuator_drive(ideal, command, previous, 1e-3);
  CHECK(d.target.rotor_speeds == Eigen::Vector4d(0.0, 0.0, 700.0, 1e4));
  CHECK(d.target.tilts == command.tilts);
  // Ideal channels take the target at once, exactly as apply_actuators() does.
  const ActuatorValues start = actuators_at_step_start(ideal, previous, d);
  CHECK(start.rotor_speeds == apply_actuators(command).rotor_speeds);
  CHECK(start.tilts == apply_actuators(command).tilts);
  const ActuatorRates r = actuator_rates(ideal, start, d);
  CHECK(r.rotor_accelerations.isZero(0.0));
  CHECK(r.tilt_rates.isZero(0.0));
}

TEST_CASE("commands are clamped into the limits and the saturation is flagged", "[actuators]") {
  ActuatorParams p;
  p.min_rotor_speed = 100.0;
  p.max_rotor_speed = 1200.0;
  p.min_tilt = deg_to_rad(-45.0);
  p.max_tilt = deg_to_rad(45.0);
  CHECK(actuator_model_active(p));
  ActuatorValues command;
  command.rotor_speeds = {50.0, 600.0, 1300.0, 800.0};
  command.tilts = {deg_to_rad(-60.0), 0.1, deg_to_rad(50.0), -0.2};
  const ActuatorDrive d = actuator_drive(p, command, ActuatorValues{}, 1e-3);
  CHECK(d.target.rotor_speeds == Eigen::Vector4d(100.0, 600.0, 1200.0, 800.0));
  CHECK(d.target.tilts == Eigen::Vector4d(p.min_tilt, 0.1, p.max_tilt, -0.2));
  CHECK(d.saturated.rotor_speed);
  CHECK(d.saturated.tilt);
  CHECK_FALSE(d.saturated.tilt_rate);
  command.rotor_speeds = {500.0, 600.0, 700.0, 800.0};
  command.tilts.setZero();
  const ActuatorDrive inside = actuator_drive(p, command, ActuatorValues{}, 1e-3);
  CHECK_FALSE(inside.saturated.rotor_speed);
  CHECK_FALSE(inside.saturated.tilt);
}

TEST_CASE("first-order lags move towards the target at (target - actual) / tau", "[actuators]") {
  ActuatorParams p;
  p.motor_time_constant = 0.02;
  p.servo_time_constant = 0.05;
  ActuatorValues command, actual;
  command.rotor_speeds.setConstant(600.0);
  command.tilts.setConstant(0.5);
  actual.rotor_speeds.setConstant(200.0);
  actual.tilts.setConstant(0.1);
  const ActuatorDrive d = actuator_drive(p, command, actual, 1e-3);
  // A lagging channel keeps its actual value at the start of the step.
  CHECK(actuators_at_step_start(p, actual, d).rotor_speeds == actual.rotor_speeds);
  const ActuatorRates r = actuator_rates(p, actual, d);
  CHECK(r.rotor_accelerations[0] == Approx(400.0 / 0.02));
  CHECK(r.tilt_rates[2] == Approx(0.4 / 0.05));
}

TEST_CASE("slew-rate limit caps the servo rate, with or without a lag", "[actuators]") {
  ActuatorParams p;
  p.max_tilt_rate = deg_to_rad(100.0);
  ActuatorValues command, actual;
  command.tilts = {deg_to_rad(30.0), deg_to_rad(0.05), 0.0, deg_to_rad(-30.0)};
  const double dt = 1e-3;
  // Ideal servo: a held ramp at the limit, or the whole gap when it is within one step's reach.
  const ActuatorDrive d = actuator_drive(p, command, actual, dt);
  CHECK(d.tilt_slope[0] == p.max_tilt_rate);
  CHECK(d.tilt_slope[1] == Approx(deg_to_rad(0.05) / dt));
  CHECK(d.tilt_slope[3] == -p.max_tilt_rate);
  CHECK(d.saturated.tilt_rate);
  CHECK(actuator_rates(p, actual, d).tilt_rates == d.tilt_slope);
  ActuatorValues after = actual;
  after.tilts = actual.tilts + dt * d.tilt_slope;
  settle_actuators(p, d, after);
  CHECK(after.tilts[1] == command.tilts[1]);         // reached within the step: lands on it exactly
  CHECK(after.tilts[0] == Approx(deg_to_rad(0.1)));  // still ramping
  // Lagging servo: the lag's rate, capped.
  p.servo_time_constant = 0.03;
  const ActuatorDrive lag = actuator_drive(p, command, actual, dt);
  const ActuatorRates r = actuator_rates(p, actual, lag);
  CHECK(r.tilt_rates[0] == p.max_tilt_rate);                  // 30 deg / 0.03 s > 100 deg/s
  CHECK(r.tilt_rates[1] == Approx(deg_to_rad(0.05) / 0.03));  // below the cap
  CHECK(lag.saturated.tilt_rate);
}
