// Loading from text (load_*_text, validate_config_text), sim.abort, and the loader's limits.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"

using namespace tiltsim;

namespace {

const std::string kSource = TILTSIM_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The message of the InputError that loading `text` as a scenario throws, or "".
std::string scenario_error(const std::string& text) {
  try {
    load_scenario_text(text, kSource + "/scenarios/t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* const kOpenLoopHead = R"(vehicle: ../configs/vehicle.yaml
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
)";

}  // namespace

TEST_CASE("loading a shipped file from text gives what loading it from disk gives") {
  for (const char* name : {"paper_pitch18", "hover", "roll_hover", "open_loop_climb",
                           "fullpose_paper_pitch18", "fullpose_hover_30_30"}) {
    const std::string path = kSource + "/scenarios/" + name + ".yaml";
    const Scenario from_file = load_scenario(path);
    const Scenario from_text = load_scenario_text(slurp(path), path);
    CHECK(from_text.name == from_file.name);
    CHECK(from_text.sim.dt == from_file.sim.dt);
    CHECK(from_text.sim.duration == from_file.sim.duration);
    CHECK(from_text.vehicle.mass == from_file.vehicle.mass);
    CHECK(from_text.control.index() == from_file.control.index());
    CHECK(validate_config_text(slurp(path), path) == ConfigKind::kScenario);
  }
  const std::string vehicle = kSource + "/configs/vehicle.yaml";
  CHECK(load_vehicle_text(slurp(vehicle), vehicle).inertia == load_vehicle(vehicle).inertia);
  const std::string gains = kSource + "/configs/gains.yaml";
  CHECK(load_gains_text(slurp(gains), gains).kp_phi == load_gains(gains).kp_phi);
  CHECK(validate_config_text(slurp(gains), gains) == ConfigKind::kGains);
}

TEST_CASE("messages from text name the virtual path and the key path") {
  CHECK(scenario_error(std::string(kOpenLoopHead) + "sim: {dt: 0.001, duration: 1.0, dtt: 1}\n") ==
        kSource +
            "/scenarios/t.yaml:4:33: sim.dtt: unknown key (did you mean 'dt'? expected one of: dt, "
            "duration, integrator, model, ground, abort)");
  try {
    load_vehicle_text("mass: 1\n", "virtual/v.yaml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "virtual/v.yaml:1:1: vehicle.gravity: missing required key");
  }
}

TEST_CASE("sim.abort takes max_tilt_deg, max_rate and min_altitude, each optional") {
  const Scenario s = load_scenario_text(std::string(kOpenLoopHead) +
                                            "sim: {dt: 0.001, duration: 1.0, abort: {max_tilt_deg: "
                                            "45, max_rate: 20, min_altitude: -2}}\n",
                                        kSource + "/scenarios/t.yaml");
  CHECK(s.sim.abort.max_tilt_deg == 45.0);
  CHECK(s.sim.abort.max_rate == 20.0);
  CHECK(s.sim.abort.min_altitude == -2.0);
  const Scenario d =
      load_scenario_text(std::string(kOpenLoopHead) + "sim: {dt: 0.001, duration: 1.0}\n",
                         kSource + "/scenarios/t.yaml");
  CHECK(d.sim.abort.max_tilt_deg == 80.0);
}

TEST_CASE("sim.abort values are checked") {
  const std::string head = std::string(kOpenLoopHead) + "sim: {dt: 0.001, duration: 1.0, abort: ";
  CHECK(scenario_error(head + "{max_tilt_deg: 0}}\n")
            .find("sim.abort.max_tilt_deg: must lie in (0, 180] degrees (got 0)") !=
        std::string::npos);
  CHECK(scenario_error(head + "{max_tilt_deg: 181}}\n").find("(got 181)") != std::string::npos);
  CHECK(
      scenario_error(head + "{max_rate: -1}}\n").find("sim.abort.max_rate: must be > 0 (got -1)") !=
      std::string::npos);
  CHECK(scenario_error(head + "{min_altitude: .nan}}\n")
            .find("sim.abort.min_altitude: must be a finite number") != std::string::npos);
  CHECK(scenario_error(head + "{max_tilt: 80}}\n")
            .find("sim.abort.max_tilt: unknown key (did you mean 'max_tilt_deg'? expected one of: "
                  "max_tilt_deg, max_rate, "
                  "min_altitude)") != std::string::npos);
}

TEST_CASE("an initial state outside sim.abort is bad input, located at initial") {
  const std::string message = scenario_error(
      std::string(kOpenLoopHead) +
      "sim: {dt: 0.001, duration: 1.0, ground: false}\ninitial: {position: [0, 0, -1]}\n");
  CHECK(message == kSource +
                       "/scenarios/t.yaml:5:10: initial: the initial state is outside sim.abort: "
                       "z = -1 is below sim.abort.min_altitude = -0.1");
}

TEST_CASE("a second YAML document is refused, not silently dropped") {
  CHECK(scenario_error(std::string(kOpenLoopHead) +
                       "sim: {dt: 0.001, duration: 1.0}\n---\nsim: {dt: 1}\n") ==
        kSource +
            "/scenarios/t.yaml:5:1: (document): a second YAML document starts here; a tiltsim "
            "file holds exactly one");
}

TEST_CASE("junk after the document is refused, and does not hang the parser") {
  // yaml-cpp 0.7's LoadAll loops forever on these (an empty document that consumes nothing).
  CHECK(scenario_error(",") ==
        kSource +
            "/scenarios/t.yaml:1:1: (document): unexpected ',' after the end of the document");
  CHECK(scenario_error("{sim: 1},\n") ==
        kSource +
            "/scenarios/t.yaml:1:9: (document): unexpected ',' after the end of the document");
}

TEST_CASE("a map with 100000 keys is checked for duplicates in linear time") {
  // A quadratic duplicate search would take minutes here; the hash set takes milliseconds. The
  // test fails by its own CTest TIMEOUT (tests/CMakeLists.txt) if the check ever becomes
  // quadratic again.
  std::string text = "sim: {dt: 0.001, duration: 1.0}\n";
  for (int i = 0; i < 100000; ++i) text += "k" + std::to_string(i) + ": 1\n";
  text += "k7: 2\n";
  CHECK(scenario_error(text) == kSource + "/scenarios/t.yaml:100002:1: k7: duplicate key");
}

TEST_CASE("a long offending value is quoted shortened") {
  const std::string message =
      scenario_error("vehicle: {mass: " + std::string(5000, 'x') + "}\nsim: {}\n");
  CHECK(message.find("vehicle.mass: expected a number, got 'xxxxx") != std::string::npos);
  CHECK(message.find("... (5000 bytes)") != std::string::npos);
  CHECK(message.size() < 300);
}
