// Strict configuration loading: the shipped files load with the values they state, and every kind
// of bad input is an InputError whose message is "FILE:LINE:COL: key.path: what is wrong".
#include <catch2/catch.hpp>
#include <string>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"

using namespace tiltsim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using tiltsim::test::input_error_message;
using tiltsim::test::source_path;
using tiltsim::test::TempDir;

namespace {

const std::string kVehicleYaml =
    "mass: 0.468\n"                              // line 1
    "gravity: 9.81\n"                            // line 2
    "arm_length: 0.225\n"                        // line 3
    "inertia: [4.856e-3, 4.856e-3, 8.801e-3]\n"  // line 4
    "thrust_coefficient: 2.98e-6\n"              // line 5
    "torque_coefficient: 1.14e-7\n";             // line 6

const std::string kGainsYaml =
    "kp_x: 6.0\nkd_x: 4.4\nkp_y: 6.0\nkd_y: 4.4\nkp_z: 8.0\nkd_z: 5.0\n"  // lines 1-6
    "kp_phi: 2000.0\nkd_phi: 120.0\nkp_theta: 2000.0\nkd_theta: 120.0\n"  // lines 7-10
    "kp_psi: 3000.0\nkd_psi: 350.0\n"                                     // lines 11-12
    "kp_phi_h: 0.5\nkd_phi_h: 0.05\nkp_theta_h: 0.5\nkd_theta_h: 0.05\n"  // lines 13-16
    "max_attitude_correction_deg: 25.0\n";                                // line 17

// `text` with `from` (which must occur) replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// A closed-loop scenario whose vehicle and gains are the shipped files (absolute paths).
// Lines: 1 vehicle, 2 gains, 3 controller, 4 sim, 5 output, 6-7 initial, 8-13 reference.
std::string closed_loop_scenario() {
  return "vehicle: " + source_path("configs/vehicle.yaml") + "\n" +  //
         "gains: " + source_path("configs/gains.yaml") + "\n" +      //
         "controller: {hover: theorem}\n"
         "sim: {dt: 0.001, duration: 1.0, integrator: euler}\n"
         "output: {every: 10}\n"
         "initial:\n"
         "  position: [0.0, 0.0, 1.0]\n"
         "reference:\n"
         "  waypoints:\n"
         "    - {t: 0.0, position: [0.0, 0.0, 1.0]}\n"
         "    - {t: 0.5, position: [0.0, 0.0, 1.5]}\n"
         "  attitude:\n"
         "    - {t: 0.0, roll_deg: 0.0, pitch_deg: 0.0, yaw_deg: 0.0}\n";
}

// An open-loop scenario. Lines: 1 vehicle, 2 sim, 3 open_loop, 4-5 entries.
std::string open_loop_scenario() {
  return "vehicle: " + source_path("configs/vehicle.yaml") + "\n" +
         "sim: {dt: 0.001, duration: 1.0}\n"
         "open_loop:\n"
         "  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}\n"
         "  - {t: 0.5, rotor_speeds: [630, 630, 630, 630], tilt_deg: [10, 0, -10, 0]}\n";
}

// Loads `text` (written to `name` in a scratch directory) with `load`; returns the error message.
template <class Loader>
std::string error_loading(const TempDir& dir, const std::string& name, const std::string& text,
                          const Loader& load) {
  const std::string path = dir.write(name, text);
  return input_error_message([&] { load(path); });
}

std::string scenario_error(const TempDir& dir, const std::string& text) {
  return error_loading(dir, "scenario.yaml", text,
                       [](const std::string& p) { return load_scenario(p); });
}

// "FILE:LINE:COL: KEY: " for a file in `dir`.
std::string where(const TempDir& dir, const std::string& name, int line, int col,
                  const std::string& key) {
  return (dir.path() / name).string() + ":" + std::to_string(line) + ":" + std::to_string(col) +
         ": " + key + ": ";
}

}  // namespace

// ---- shipped files --------------------------------------------------------------------------

TEST_CASE("the shipped vehicle and gains load with the values they state", "[config]") {
  const Vehicle v = load_vehicle(source_path("configs/vehicle.yaml"));
  CHECK(v.mass == 0.468);
  CHECK(v.gravity == 9.81);
  CHECK(v.arm_length == 0.225);
  CHECK(v.inertia == Eigen::Vector3d(4.856e-3, 4.856e-3, 8.801e-3));
  CHECK(v.thrust_coefficient == 2.98e-6);
  CHECK(v.torque_coefficient == 1.14e-7);
  CHECK(v.linear_drag == Eigen::Vector3d::Zero());
  CHECK(v.angular_drag == Eigen::Vector3d::Zero());

  const Gains g = load_gains(source_path("configs/gains.yaml"));
  CHECK(g.kp_x == 6.0);
  CHECK(g.kd_z == 5.0);
  CHECK(g.kp_phi == 2000.0);
  CHECK(g.kd_psi == 350.0);
  CHECK(g.kd_theta_h == 0.05);
  CHECK(g.max_attitude_correction == deg_to_rad(25.0));  // converted once, at the edge
}

TEST_CASE("the paper scenario loads as Sec. IV's set-up", "[config]") {
  const Scenario s = load_scenario(source_path("scenarios/paper_pitch18.yaml"));
  CHECK(s.name == "paper_pitch18");
  CHECK(s.vehicle.mass == 0.468);
  CHECK(s.sim.dt == 0.001);
  CHECK(s.sim.duration == 12.0);
  CHECK(s.sim.integrator == Integrator::kEuler);
  CHECK(s.output.every == 1);
  CHECK(s.initial.p_WB == Eigen::Vector3d(0.1, 0.05, 0.0));
  CHECK(s.initial.q_WB.coeffs() == Eigen::Quaterniond::Identity().coeffs());
  REQUIRE(std::holds_alternative<ClosedLoop>(s.control));
  const ClosedLoop& c = std::get<ClosedLoop>(s.control);
  CHECK(c.hover == HoverMode::kTheorem);
  CHECK(c.gains.kp_phi == 2000.0);
  REQUIRE(c.reference.waypoints().size() == 4);
  CHECK(c.reference.waypoints().back().t == 9.0);
  CHECK(c.reference.waypoints().back().position == Eigen::Vector3d(6.5, 0.3, 1.0));
  REQUIRE(c.reference.attitude().size() == 3);
  CHECK(c.reference.attitude()[2].t == 4.0);
  CHECK(c.reference.attitude()[2].attitude.pitch == deg_to_rad(18.0));
  CHECK(c.reference.attitude()[2].attitude.roll == 0.0);
}

TEST_CASE("every shipped scenario loads, and validate tells the kinds apart", "[config]") {
  for (const char* name :
       {"paper_pitch18", "hover", "roll_hover", "open_loop_climb", "fullpose_paper_pitch18",
        "fullpose_paper_pitch18_actuated", "fullpose_hover_30_30", "fullpose_translate_level",
        "fullpose_attitude_sweep"}) {
    const std::string path = source_path(std::string("scenarios/") + name + ".yaml");
    INFO(path);
    CHECK(load_scenario(path).name == name);
    CHECK(validate_config_file(path) == ConfigKind::kScenario);
  }
  CHECK(validate_config_file(source_path("configs/vehicle.yaml")) == ConfigKind::kVehicle);
  CHECK(validate_config_file(source_path("configs/gains.yaml")) == ConfigKind::kGains);
  for (const char* gains :
       {"configs/gains_full_pose.yaml", "configs/gains_full_pose_actuated.yaml"}) {
    CHECK(validate_config_file(source_path(gains)) == ConfigKind::kGainsFullPose);
  }
}

TEST_CASE("an open-loop scenario loads its schedule, converting tilts to radians", "[config]") {
  TempDir dir;
  const Scenario s = load_scenario(dir.write("ol.yaml", open_loop_scenario()));
  REQUIRE(std::holds_alternative<OpenLoop>(s.control));
  const OpenLoop& o = std::get<OpenLoop>(s.control);
  REQUIRE(o.schedule.size() == 2);
  CHECK(o.schedule[1].t == 0.5);
  CHECK(o.schedule[1].command.rotor_speeds == Eigen::Vector4d::Constant(630));
  CHECK(o.schedule[1].command.tilts == Eigen::Vector4d(deg_to_rad(10), 0, deg_to_rad(-10), 0));
  // Each entry holds from its t until the next.
  CHECK(o.at(0.0).rotor_speeds[0] == 620);
  CHECK(o.at(0.4999).rotor_speeds[0] == 620);
  CHECK(o.at(0.5).rotor_speeds[0] == 630);
  CHECK(o.at(7.0).rotor_speeds[0] == 630);
}

TEST_CASE("a sub-file path is relative to the including file, not to the working directory",
          "[config]") {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "sub");
  dir.write("sub/heavy.yaml", replaced(kVehicleYaml, "mass: 0.468", "mass: 2.5"));
  const std::string text =
      replaced(open_loop_scenario(), source_path("configs/vehicle.yaml"), "sub/heavy.yaml");
  CHECK(load_scenario(dir.write("s.yaml", text)).vehicle.mass == 2.5);
}

TEST_CASE("vehicle and gains may be given inline", "[config]") {
  TempDir dir;
  std::string inline_vehicle = "vehicle:\n";
  std::string rest = kVehicleYaml;
  for (std::size_t at = 0; at < rest.size();) {
    const std::size_t end = rest.find('\n', at);
    inline_vehicle += "  " + rest.substr(at, end - at + 1);
    at = end + 1;
  }
  const std::string text =
      replaced(closed_loop_scenario(), "vehicle: " + source_path("configs/vehicle.yaml") + "\n",
               inline_vehicle);
  const Scenario s = load_scenario(dir.write("s.yaml", text));
  CHECK(s.vehicle.arm_length == 0.225);
}

// ---- errors, asserted by message -----------------------------------------------------------

TEST_CASE("an unknown key is named with its file, line, column and key path", "[config][errors]") {
  TempDir dir;
  SECTION("in a gains file") {
    const std::string msg = error_loading(
        dir, "gains.yaml", replaced(kGainsYaml, "kd_phi: 120.0\n", "kd_phi: 120.0\nkp_phii: 1.0\n"),
        load_gains);
    CHECK_THAT(msg, StartsWith(where(dir, "gains.yaml", 9, 1, "gains.kp_phii") + "unknown key"));
    CHECK_THAT(msg, Contains("kp_phi, kd_phi"));  // the accepted keys are listed
  }
  SECTION("in a scenario's inline section") {
    const std::string msg = scenario_error(
        dir, replaced(closed_loop_scenario(), "integrator: euler}", "integrator: euler, dtt: 1}"));
    CHECK_THAT(msg, StartsWith(where(dir, "scenario.yaml", 4, 52, "sim.dtt") + "unknown key"));
  }
  SECTION("in a waypoint") {
    const std::string msg = scenario_error(
        dir, replaced(closed_loop_scenario(),
                      "{t: 0.5, position:", "{t: 0.5, positon: [1, 1, 1], position:"));
    CHECK_THAT(msg,
               StartsWith(where(dir, "scenario.yaml", 11, 16, "reference.waypoints[1].positon") +
                          "unknown key"));
  }
}

TEST_CASE("an unknown key's message lists every accepted key, also those not present",
          "[config][errors]") {
  // A misspelt optional key must point the user at the right spelling, which is only possible
  // if the list holds the keys the section accepts, not only the ones the file happens to use.
  TempDir dir;
  const std::string top =
      scenario_error(dir, replaced(closed_loop_scenario(), "output:", "outptu:"));
  CHECK_THAT(top, StartsWith(where(dir, "scenario.yaml", 5, 1, "outptu") + "unknown key"));
  CHECK_THAT(top, Contains("output"));
  const std::string initial =
      scenario_error(dir, replaced(closed_loop_scenario(), "  position: [0.0, 0.0, 1.0]\nreference",
                                   "  positon: [0.0, 0.0, 1.0]\nreference"));
  CHECK_THAT(initial,
             StartsWith(where(dir, "scenario.yaml", 7, 3, "initial.positon") + "unknown key"));
  CHECK_THAT(initial, Contains("position"));
}

TEST_CASE("a missing key is reported at its parent map's position", "[config][errors]") {
  TempDir dir;
  SECTION("top level of a vehicle file: the document's first key") {
    const std::string msg =
        error_loading(dir, "v.yaml", replaced(kVehicleYaml, "mass: 0.468\n", ""), load_vehicle);
    CHECK(msg == where(dir, "v.yaml", 1, 1, "vehicle.mass") + "missing required key");
  }
  SECTION("inside a flow map: its opening brace") {
    const std::string msg =
        scenario_error(dir, replaced(closed_loop_scenario(), "dt: 0.001, duration: 1.0, ", ""));
    CHECK(msg == where(dir, "scenario.yaml", 4, 6, "sim.dt") + "missing required key");
  }
  SECTION("inside a block map: its first key") {
    const std::string msg =
        scenario_error(dir, replaced(closed_loop_scenario(), "  waypoints:\n", "  waypointz:\n"));
    // reference's block map starts at line 9, column 3; reading stops at the first problem.
    CHECK(msg == where(dir, "scenario.yaml", 9, 3, "reference.waypoints") + "missing required key");
  }
  SECTION("a required section") {
    const std::string msg =
        scenario_error(dir, replaced(closed_loop_scenario(),
                                     "sim: {dt: 0.001, duration: 1.0, integrator: euler}\n", ""));
    CHECK(msg == where(dir, "scenario.yaml", 1, 1, "sim") + "missing required key");
  }
  SECTION("neither closed nor open loop") {
    TempDir d;
    const std::string msg = scenario_error(d, "vehicle: " + source_path("configs/vehicle.yaml") +
                                                  "\nsim: {dt: 0.001, duration: 1.0}\n");
    CHECK_THAT(msg,
               StartsWith(where(d, "scenario.yaml", 1, 1, "(document)") + "missing required key"));
    CHECK_THAT(msg, Contains("open_loop"));
  }
}

TEST_CASE("a wrong type is an error naming what was found", "[config][errors]") {
  TempDir dir;
  auto vehicle_error = [&](const std::string& from, const std::string& to) {
    return error_loading(dir, "v.yaml", replaced(kVehicleYaml, from, to), load_vehicle);
  };
  CHECK(vehicle_error("mass: 0.468", "mass: heavy") ==
        where(dir, "v.yaml", 1, 7, "vehicle.mass") + "expected a number, got 'heavy'");
  CHECK(vehicle_error("mass: 0.468", "mass: \"0.5\"") ==
        where(dir, "v.yaml", 1, 7, "vehicle.mass") +
            "expected a number, got the quoted string '0.5'");
  CHECK(vehicle_error("mass: 0.468", "mass: [1, 2]") ==
        where(dir, "v.yaml", 1, 7, "vehicle.mass") + "expected a number, got a sequence");
  // An empty value has no position of its own: it is located at its key.
  CHECK(vehicle_error("mass: 0.468", "mass: ~") ==
        where(dir, "v.yaml", 1, 1, "vehicle.mass") + "expected a number, got nothing");
  CHECK(vehicle_error("inertia: [4.856e-3, 4.856e-3, 8.801e-3]", "inertia: 4.856e-3") ==
        where(dir, "v.yaml", 4, 10, "vehicle.inertia") +
            "expected a sequence of 3 numbers, got '4.856e-3'");
  CHECK(vehicle_error("8.801e-3]", "big]") ==
        where(dir, "v.yaml", 4, 31, "vehicle.inertia[2]") + "expected a number, got 'big'");
  // Whole numbers where a count is expected.
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(), "every: 10", "every: 2.5")) ==
        where(dir, "scenario.yaml", 5, 17, "output.every") + "expected a whole number, got '2.5'");
  // A map where a map is expected.
  CHECK(scenario_error(
            dir, replaced(closed_loop_scenario(),
                          "sim: {dt: 0.001, duration: 1.0, integrator: euler}", "sim: fast")) ==
        where(dir, "scenario.yaml", 4, 6, "sim") + "expected a map, got 'fast'");
}

TEST_CASE("a scalar tagged !!str is a string, not a number", "[config][errors]") {
  // YAML's core schema: `!!str 0.5` is the string "0.5", like the quoted "0.5" rejected above.
  TempDir dir;
  const std::string msg = error_loading(
      dir, "v.yaml", replaced(kVehicleYaml, "mass: 0.468", "mass: !!str 0.5"), load_vehicle);
  CHECK_THAT(msg, StartsWith(where(dir, "v.yaml", 1, 7, "vehicle.mass") + "expected a number"));
}

TEST_CASE("a sequence of the wrong length is an error", "[config][errors]") {
  TempDir dir;
  CHECK(error_loading(dir, "v.yaml",
                      replaced(kVehicleYaml, "4.856e-3, 4.856e-3, 8.801e-3", "4.856e-3, 8.801e-3"),
                      load_vehicle) ==
        where(dir, "v.yaml", 4, 10, "vehicle.inertia") + "expected 3 numbers, got 2");
  CHECK(scenario_error(dir,
                       replaced(open_loop_scenario(), "[620, 620, 620, 620]", "[620, 620, 620]")) ==
        where(dir, "scenario.yaml", 4, 28, "open_loop[0].rotor_speeds") +
            "expected 4 numbers, got 3");
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(),
                                     "  waypoints:\n    - {t: 0.0, position: [0.0, 0.0, 1.0]}\n    "
                                     "- {t: 0.5, position: [0.0, 0.0, 1.5]}\n",
                                     "  waypoints: []\n")) ==
        where(dir, "scenario.yaml", 9, 14, "reference.waypoints") + "must not be empty");
}

TEST_CASE("non-finite numbers are rejected", "[config][errors]") {
  TempDir dir;
  for (const char* bad : {".nan", ".NaN", ".inf", "-.inf", ".Inf"}) {
    INFO(bad);
    CHECK(error_loading(dir, "v.yaml",
                        replaced(kVehicleYaml, "mass: 0.468", std::string("mass: ") + bad),
                        load_vehicle) == where(dir, "v.yaml", 1, 7, "vehicle.mass") +
                                             "must be a finite number (got '" + bad + "')");
  }
  // Also where no range check would catch it: an initial velocity.
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(), "position: [0.0, 0.0, 1.0]\nreference",
                                     "position: [0.0, 0.0, .nan]\nreference")) ==
        where(dir, "scenario.yaml", 7, 24, "initial.position[2]") +
            "must be a finite number (got '.nan')");
}

TEST_CASE("non-physical vehicle values are rejected with the value", "[config][errors]") {
  TempDir dir;
  auto vehicle_error = [&](const std::string& from, const std::string& to) {
    return error_loading(dir, "v.yaml", replaced(kVehicleYaml, from, to), load_vehicle);
  };
  CHECK(vehicle_error("mass: 0.468", "mass: -0.5") ==
        where(dir, "v.yaml", 1, 7, "vehicle.mass") + "must be > 0 (got -0.5)");
  CHECK(vehicle_error("mass: 0.468", "mass: 0") ==
        where(dir, "v.yaml", 1, 7, "vehicle.mass") + "must be > 0 (got 0)");
  CHECK(vehicle_error("arm_length: 0.225", "arm_length: 0.0") ==
        where(dir, "v.yaml", 3, 13, "vehicle.arm_length") + "must be > 0 (got 0)");
  CHECK(vehicle_error("[4.856e-3, 4.856e-3,", "[4.856e-3, -1,") ==
        where(dir, "v.yaml", 4, 10, "vehicle.inertia") + "element 1 must be > 0 (got -1)");
  CHECK(vehicle_error("torque_coefficient: 1.14e-7", "torque_coefficient: -1e-9") ==
        where(dir, "v.yaml", 6, 21, "vehicle.torque_coefficient") + "must be >= 0 (got -1e-09)");
  // Km = 0 is allowed (Theorems 1-2's setting).
  TempDir d2;
  CHECK(
      load_vehicle(d2.write("v.yaml", replaced(kVehicleYaml, "1.14e-7", "0"))).torque_coefficient ==
      0.0);
}

TEST_CASE("dt must be > 0 and duration a whole number of steps", "[config][errors]") {
  TempDir dir;
  auto with_sim = [&](const std::string& sim) {
    return scenario_error(dir, replaced(closed_loop_scenario(),
                                        "{dt: 0.001, duration: 1.0, integrator: euler}", sim));
  };
  CHECK(with_sim("{dt: 0, duration: 1.0}") ==
        where(dir, "scenario.yaml", 4, 11, "sim.dt") + "must be > 0 (got 0)");
  CHECK(with_sim("{dt: -0.001, duration: 1.0}") ==
        where(dir, "scenario.yaml", 4, 11, "sim.dt") + "must be > 0 (got -0.001)");
  CHECK(with_sim("{dt: 0.001, duration: 0}") ==
        where(dir, "scenario.yaml", 4, 28, "sim.duration") + "must be > 0 (got 0)");
  CHECK_THAT(with_sim("{dt: 0.0007, duration: 1.0}"),
             StartsWith(where(dir, "scenario.yaml", 4, 29, "sim.duration") +
                        "must be a whole number of steps of sim.dt"));
  CHECK_THAT(
      with_sim("{dt: 2.0, duration: 1.0}"),
      StartsWith(where(dir, "scenario.yaml", 4, 11, "sim.dt") + "must not exceed sim.duration"));
  CHECK(with_sim("{dt: 0.001, duration: 1.0, integrator: rk5}") ==
        where(dir, "scenario.yaml", 4, 45, "sim.integrator") +
            "unknown integrator 'rk5' (expected: euler, rk4)");
  // A whole number of steps is accepted even when duration / dt is not exact in binary.
  TempDir d2;
  const Scenario s = load_scenario(
      d2.write("s.yaml", replaced(closed_loop_scenario(), "duration: 1.0", "duration: 0.3")));
  CHECK(s.sim.duration == 0.3);
}

TEST_CASE("schedule times must be >= 0 and strictly increasing", "[config][errors]") {
  TempDir dir;
  CHECK(scenario_error(
            dir, replaced(closed_loop_scenario(), "{t: 0.5, position", "{t: 0.0, position")) ==
        where(dir, "scenario.yaml", 11, 11, "reference.waypoints[1].t") +
            "times must be strictly increasing (got 0 after 0)");
  CHECK(scenario_error(dir,
                       replaced(closed_loop_scenario(), "{t: 0.0, position", "{t: -1, position")) ==
        where(dir, "scenario.yaml", 10, 11, "reference.waypoints[0].t") + "must be >= 0 (got -1)");
  CHECK(scenario_error(dir, replaced(open_loop_scenario(), "{t: 0.5,", "{t: 0.0,")) ==
        where(dir, "scenario.yaml", 5, 9, "open_loop[1].t") +
            "times must be strictly increasing (got 0 after 0)");
  CHECK(scenario_error(dir, replaced(open_loop_scenario(), "{t: 0.0,", "{t: 0.1,")) ==
        where(dir, "scenario.yaml", 4, 9, "open_loop[0].t") +
            "the first entry must be at t = 0 (got 0.1)");
}

TEST_CASE("out-of-range commands and references are rejected", "[config][errors]") {
  TempDir dir;
  CHECK_THAT(scenario_error(dir, replaced(open_loop_scenario(), "[620, 620, 620, 620]",
                                          "[620, 620, 620, -1]")),
             StartsWith(where(dir, "scenario.yaml", 4, 28, "open_loop[0].rotor_speeds") +
                        "element 3 must be >= 0"));
  CHECK_THAT(scenario_error(dir, replaced(open_loop_scenario(), "tilt_deg: [0, 0, 0, 0]",
                                          "tilt_deg: [0, 90, 0, 0]")),
             StartsWith(where(dir, "scenario.yaml", 4, 60, "open_loop[0].tilt_deg") +
                        "element 1 must lie in (-90, 90)"));
  CHECK_THAT(
      scenario_error(dir, replaced(closed_loop_scenario(), "pitch_deg: 0.0", "pitch_deg: -90")),
      StartsWith(where(dir, "scenario.yaml", 13, 42, "reference.attitude[0].pitch_deg") +
                 "must lie in (-90, 90)"));
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(), "every: 10", "every: 0")) ==
        where(dir, "scenario.yaml", 5, 17, "output.every") + "must be >= 1 (got 0)");
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(), "hover: theorem", "hover: exact")) ==
        where(dir, "scenario.yaml", 3, 21, "controller.hover") +
            "unknown hover mode 'exact' (expected: theorem, trim)");
}

TEST_CASE("open_loop cannot be combined with gains, reference or controller", "[config][errors]") {
  TempDir dir;
  const std::string gains_line = "gains: " + source_path("configs/gains.yaml") + "\n";
  CHECK_THAT(scenario_error(dir, open_loop_scenario() + gains_line),
             StartsWith(where(dir, "scenario.yaml", 6, 8, "gains") +
                        "not allowed together with open_loop"));
  CHECK_THAT(scenario_error(dir, open_loop_scenario() + "controller: {hover: theorem}\n"),
             StartsWith(where(dir, "scenario.yaml", 6, 13, "controller") +
                        "not allowed together with open_loop"));
  CHECK_THAT(scenario_error(dir, open_loop_scenario() +
                                     "reference: {waypoints: [{t: 0, position: [0, 0, 1]}]}\n"),
             StartsWith(where(dir, "scenario.yaml", 6, 12, "reference") +
                        "not allowed together with open_loop"));
}

TEST_CASE("a duplicate key is an error at its second occurrence", "[config][errors]") {
  TempDir dir;
  CHECK(scenario_error(dir, closed_loop_scenario() + "sim: {dt: 0.002, duration: 1.0}\n") ==
        where(dir, "scenario.yaml", 14, 1, "sim") + "duplicate key");
  CHECK(error_loading(dir, "v.yaml", kVehicleYaml + "mass: 1.0\n", load_vehicle) ==
        where(dir, "v.yaml", 7, 1, "vehicle.mass") + "duplicate key");
  CHECK(scenario_error(dir,
                       replaced(closed_loop_scenario(), "{dt: 0.001,", "{dt: 0.001, dt: 0.002,")) ==
        where(dir, "scenario.yaml", 4, 18, "sim.dt") + "duplicate key");
}

TEST_CASE("a missing or unreadable sub-file is reported at the reference to it",
          "[config][errors]") {
  TempDir dir;
  const std::string vehicle_line = "vehicle: " + source_path("configs/vehicle.yaml");
  const std::string missing = (dir.path() / "nothere.yaml").string();
  CHECK(scenario_error(dir,
                       replaced(closed_loop_scenario(), vehicle_line, "vehicle: nothere.yaml")) ==
        where(dir, "scenario.yaml", 1, 10, "vehicle") + "'" + missing +
            "': cannot read: No such file or directory");
  dir.write("empty.yaml", "\n  \n");
  CHECK_THAT(
      scenario_error(dir, replaced(closed_loop_scenario(), vehicle_line, "vehicle: empty.yaml")),
      StartsWith(where(dir, "scenario.yaml", 1, 10, "vehicle")) && Contains("file is empty"));
  std::filesystem::create_directory(dir.path() / "adir");
  CHECK_THAT(
      scenario_error(dir, replaced(closed_loop_scenario(), vehicle_line, "vehicle: adir")),
      StartsWith(where(dir, "scenario.yaml", 1, 10, "vehicle")) && Contains("is a directory"));
}

TEST_CASE("an error inside a sub-file names that file and the including key", "[config][errors]") {
  TempDir dir;
  dir.write("v.yaml", replaced(kVehicleYaml, "mass: 0.468", "mass: -0.5"));
  const std::string vehicle_line = "vehicle: " + source_path("configs/vehicle.yaml");
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(), vehicle_line, "vehicle: v.yaml")) ==
        where(dir, "v.yaml", 1, 7, "vehicle.mass") + "must be > 0 (got -0.5)");
  dir.write("g.yaml", replaced(kGainsYaml, "kp_z: 8.0", "kp_z: -8.0"));
  const std::string gains_line = "gains: " + source_path("configs/gains.yaml");
  CHECK(scenario_error(dir, replaced(closed_loop_scenario(), gains_line, "gains: g.yaml")) ==
        where(dir, "g.yaml", 5, 7, "gains.kp_z") + "must be >= 0 (got -8)");
}

TEST_CASE("malformed, empty and unrecognisable files are errors", "[config][errors]") {
  TempDir dir;
  CHECK(error_loading(dir, "e.yaml", "", [](const std::string& p) { return load_scenario(p); }) ==
        (dir.path() / "e.yaml").string() + ": file is empty (no YAML document)");
  CHECK_THAT(error_loading(dir, "m.yaml", "mass: [1\n", load_vehicle),
             StartsWith((dir.path() / "m.yaml").string() + ":2:1: vehicle: malformed YAML"));
  CHECK_THAT(error_loading(dir, "seq.yaml", "- 1\n- 2\n", validate_config_file),
             StartsWith(where(dir, "seq.yaml", 1, 1, "(document)") + "expected a map"));
  CHECK_THAT(
      error_loading(dir, "what.yaml", "colour: blue\n", validate_config_file),
      StartsWith(where(dir, "what.yaml", 1, 1, "(document)") + "cannot tell what this file is"));
  const std::string no_file = (dir.path() / "absent.yaml").string();
  CHECK(input_error_message([&] { load_scenario(no_file); }) ==
        no_file + ": cannot read: No such file or directory");
}

TEST_CASE("validate checks a file by its kind", "[config][errors]") {
  TempDir dir;
  CHECK_THAT(error_loading(dir, "v.yaml", replaced(kVehicleYaml, "gravity: 9.81", "gravity: -9.81"),
                           validate_config_file),
             StartsWith(where(dir, "v.yaml", 2, 10, "vehicle.gravity") + "must be > 0"));
  CHECK_THAT(error_loading(dir, "g.yaml",
                           replaced(kGainsYaml, "max_attitude_correction_deg: 25.0",
                                    "max_attitude_correction_deg: 95"),
                           validate_config_file),
             StartsWith(where(dir, "g.yaml", 17, 30, "gains.max_attitude_correction_deg") +
                        "must lie in (0, 90)"));
}
