// Strict loading of the model-fidelity keys (model_keys.hpp), errors asserted by message.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/frames.hpp"

using namespace tiltsim;

namespace {

const char* const kVehicle =
    "  mass: 0.468\n  gravity: 9.81\n  arm_length: 0.225\n  inertia: [4.856e-3, 4.856e-3, "
    "8.801e-3]\n"
    "  thrust_coefficient: 2.98e-6\n  torque_coefficient: 1.14e-7\n";

// Writes an open-loop scenario with an inline vehicle; `vehicle_extra`, `sim_extra` and
// `initial` are spliced in. Returns its path.
std::string write_scenario(const std::string& name, const std::string& vehicle_extra,
                           const std::string& sim_extra, const std::string& initial = "") {
  const std::filesystem::path dir = tiltsim::test::scratch_root() / "tiltsim_config_model_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream out(path);
  out << "vehicle:\n"
      << kVehicle << vehicle_extra << "sim: {dt: 0.001, duration: 0.01" << sim_extra << "}\n"
      << initial
      << "open_loop:\n  - {t: 0.0, rotor_speeds: [600, 600, 600, 600], tilt_deg: [0, 0, 0, 0]}\n";
  return path;
}

std::string error_of(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("actuator, model and ground keys are read into the structs, in SI", "[config_model]") {
  const std::string path =
      write_scenario("all_keys",
                     "  rotor_speed_limits: [10.0, 1200.0]\n  motor_time_constant: 0.02\n"
                     "  tilt_limits_deg: [-45.0, 30.0]\n  tilt_rate_limit_deg_s: 300.0\n"
                     "  servo_time_constant: 0.03\n  rotor_inertia: 6.0e-5\n",
                     ", model: paper, ground: false, abort: {min_altitude: -2.0}",
                     "initial:\n  position: [0, 0, -1.0]\n  rotor_speeds: [1, 2, 3, 4]\n  "
                     "tilt_deg: [10, 0, -10, 0]\n");
  const Scenario s = load_scenario(path);
  const ActuatorParams& a = s.vehicle.actuators;
  CHECK(a.min_rotor_speed == 10.0);
  CHECK(a.max_rotor_speed == 1200.0);
  CHECK(a.motor_time_constant == 0.02);
  CHECK(a.min_tilt == deg_to_rad(-45.0));
  CHECK(a.max_tilt == deg_to_rad(30.0));
  CHECK(a.max_tilt_rate == deg_to_rad(300.0));
  CHECK(a.servo_time_constant == 0.03);
  CHECK(a.rotor_inertia == 6.0e-5);
  CHECK(s.sim.model == DynamicsModel::kPaper);
  CHECK_FALSE(s.sim.ground);
  CHECK(s.initial.actuators.rotor_speeds == Eigen::Vector4d(1, 2, 3, 4));
  CHECK(s.initial.actuators.tilts[2] == deg_to_rad(-10.0));
}

TEST_CASE("defaults: rigid body, ground on, ideal actuators", "[config_model]") {
  const Scenario s = load_scenario(write_scenario("defaults", "", ""));
  CHECK(s.sim.model == DynamicsModel::kRigidBody);
  CHECK(s.sim.ground);
  CHECK_FALSE(actuator_model_active(s.vehicle.actuators));
  CHECK(s.vehicle.actuators.rotor_inertia == 0.0);
}

TEST_CASE("bad model-fidelity values are located errors", "[config_model]") {
  struct Bad {
    const char* name;
    std::string vehicle, sim, initial, expected;
  };
  const Bad cases[] = {
      {"model", "", ", model: quaternion", "",
       ":8:41: sim.model: unknown model 'quaternion' (expected: rigid_body, paper)"},
      {"ground", "", ", ground: maybe", "", "sim.ground: expected true or false, got 'maybe'"},
      {"speed_order", "  rotor_speed_limits: [1200, 100]\n", "", "",
       ":8:23: vehicle.rotor_speed_limits: min must be < max (got [1200, 100])"},
      {"speed_negative", "  rotor_speed_limits: [-1, 100]\n", "", "",
       "vehicle.rotor_speed_limits: min must be >= 0 rad/s (got -1)"},
      {"speed_length", "  rotor_speed_limits: [0, 100, 200]\n", "", "",
       "vehicle.rotor_speed_limits: expected [min, max], two numbers, got 3"},
      {"tilt_range", "  tilt_limits_deg: [-95, 45]\n", "", "",
       "vehicle.tilt_limits_deg: must lie in (-90, 90) degrees (got [-95, 45])"},
      {"rate_zero", "  tilt_rate_limit_deg_s: 0\n", "", "",
       "vehicle.tilt_rate_limit_deg_s: must be > 0 deg/s (got 0)"},
      {"motor_tau", "  motor_time_constant: -0.01\n", "", "",
       "vehicle.motor_time_constant: must be >= 0 (got -0.01)"},
      {"servo_tau", "  servo_time_constant: .nan\n", "", "",
       "vehicle.servo_time_constant: must be a finite number"},
      {"inertia", "  rotor_inertia: -1e-5\n", "", "",
       "vehicle.rotor_inertia: must be >= 0 (got -1e-05)"},
      {"unknown", "  motor_lag: 0.02\n", "", "", "vehicle.motor_lag: unknown key"},
      {"init_speed", "", "", "initial:\n  rotor_speeds: [1, -2, 3, 4]\n",
       "initial.rotor_speeds: element 1 must be >= 0 (got -2)"},
      {"init_tilt", "", "", "initial:\n  tilt_deg: [0, 0, 90, 0]\n",
       "initial.tilt_deg: element 2 must lie in (-90, 90) degrees (got 90)"},
      {"below_ground", "", "", "initial:\n  position: [0, 0, -0.5]\n",
       ":10:13: initial.position: z must be >= 0 with sim.ground: true, the ground is at z = 0 "
       "(got -0.5)"},
  };
  for (const Bad& b : cases) {
    const std::string message =
        error_of(write_scenario(std::string("bad_") + b.name, b.vehicle, b.sim, b.initial));
    INFO(b.name << ": " << message);
    CHECK_THAT(message, Catch::Contains(b.expected));
  }
}
