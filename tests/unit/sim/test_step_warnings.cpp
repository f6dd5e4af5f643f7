// The time step against the actuators' time constants (step_warnings.hpp).
#include <catch2/catch.hpp>

#include "tiltsim/sim/step_warnings.hpp"

using namespace tiltsim;

TEST_CASE("a step too coarse for a time constant is reported with its numbers",
          "[actuators][step]") {
  ActuatorParams p;
  CHECK(actuator_step_warnings(p, 0.01, Integrator::kEuler).empty());  // ideal: nothing to say
  p.motor_time_constant = 0.02;
  CHECK(actuator_step_warnings(p, 0.004, Integrator::kEuler).empty());  // dt = tau / 5
  const auto inaccurate = actuator_step_warnings(p, 0.005, Integrator::kEuler);
  REQUIRE(inaccurate.size() == 1);
  CHECK_THAT(inaccurate[0], Catch::Contains("motor_time_constant = 0.02 s with dt = 0.005 s") &&
                                Catch::Contains("inaccurate") && Catch::Contains("0.004 s"));
  // Euler's discrete lag decays by 1 - dt/tau = 0.75 a step: time constant -dt/ln(0.75) = 0.0174 s.
  CHECK_THAT(inaccurate[0], Catch::Contains("0.0174 s"));
  const auto unstable = actuator_step_warnings(p, 0.05, Integrator::kEuler);
  REQUIRE(unstable.size() == 1);
  CHECK_THAT(unstable[0], Catch::Contains("unstable") && Catch::Contains("0.04 s"));
  CHECK(actuator_step_warnings(p, 0.005, Integrator::kRk4).empty());  // RK4: fine up to dt = tau
  p.servo_time_constant = 0.001;
  const auto both = actuator_step_warnings(p, 0.005, Integrator::kRk4);
  REQUIRE(both.size() == 1);
  CHECK_THAT(both[0], Catch::Contains("servo_time_constant") && Catch::Contains("unstable"));
}
