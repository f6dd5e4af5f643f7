// Actuator stage: ideal actuators, except that a rotor cannot spin backwards.
#include <catch2/catch.hpp>

#include "tiltsim/model/actuators.hpp"

using namespace tiltsim;

TEST_CASE("actuators pass commands through and clamp negative rotor speeds at zero",
          "[actuators]") {
  ActuatorValues command;
  command.rotor_speeds = {650.0, -20.0, 0.0, 1e-3};
  command.tilts = {0.3, -0.2, -0.3, 0.2};
  const ActuatorValues applied = apply_actuators(command);
  CHECK(applied.rotor_speeds == Eigen::Vector4d(650.0, 0.0, 0.0, 1e-3));
  CHECK(applied.tilts == command.tilts);  // tilts are ideal: any commanded value is applied
}
