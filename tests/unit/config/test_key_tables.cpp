// The key tables (src/config/key_tables.hpp) against the loader that reads through them and the
// schema generated from them (tiltsim/config/schema.hpp).
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "config/key_tables.hpp"
#include "config/section_reader.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/config/schema.hpp"
#include "tiltsim/core/error.hpp"

using namespace tiltsim;

namespace {

const std::string kVehicle =
    "{mass: 0.468, gravity: 9.81, arm_length: 0.225, inertia: [4.856e-3, 4.856e-3, 8.801e-3], "
    "thrust_coefficient: 2.98e-6, torque_coefficient: 1.14e-7}";

std::string scenario_error(const std::string& text) {
  try {
    load_scenario_text(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// The keys after "expected one of: " in an unknown-key message, sorted.
std::vector<std::string> accepted_keys(const std::string& message) {
  const std::string marker = "expected one of: ";
  const std::size_t at = message.find(marker);
  REQUIRE(at != std::string::npos);
  std::string list = message.substr(at + marker.size());
  list.pop_back();  // ")"
  std::vector<std::string> keys;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(", ", start);
    keys.push_back(list.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<std::string> table_keys(const config::Section& section) {
  std::vector<std::string> keys;
  for (const config::KeySpec& spec : section.keys) keys.emplace_back(spec.key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

TEST_CASE("the loader accepts exactly the keys of each table", "[key_tables]") {
  const std::string open = "open_loop: [{t: 0, rotor_speeds: [1, 1, 1, 1], tilt_deg: [0, 0, 0, 0]";
  const std::string head = "vehicle: " + kVehicle + "\n";
  std::string gains = "{";
  for (const config::KeySpec& spec : config::kGainsSection.keys) {
    gains += std::string(spec.key) + ": 1, ";
  }
  gains += "zz: 1}";
  struct Case {
    const config::Section* section;
    std::string text;
  };
  const Case cases[] = {
      {&config::kScenarioSection, head + "sim: {dt: 0.1, duration: 1}\n" + open + "}]\nzz: 1\n"},
      {&config::kSimSection, head + "sim: {dt: 0.1, duration: 1, zz: 1}\n" + open + "}]\n"},
      {&config::kAbortSection,
       head + "sim: {dt: 0.1, duration: 1, abort: {zz: 1}}\n" + open + "}]\n"},
      {&config::kOutputSection,
       head + "sim: {dt: 0.1, duration: 1}\noutput: {zz: 1}\n" + open + "}]\n"},
      {&config::kInitialSection,
       head + "sim: {dt: 0.1, duration: 1}\ninitial: {zz: 1}\n" + open + "}]\n"},
      {&config::kOpenLoopSection, head + "sim: {dt: 0.1, duration: 1}\n" + open + ", zz: 1}]\n"},
      {&config::kVehicleSection, "vehicle: " + kVehicle.substr(0, kVehicle.size() - 1) +
                                     ", zz: 1}\nsim: {dt: 0.1, duration: 1}\n" + open + "}]\n"},
      {&config::kGainsSection,
       head + "sim: {dt: 0.1, duration: 1}\ngains: " + gains + "\nreference: {}\n"},
      {&config::kControllerSection,
       head + "sim: {dt: 0.1, duration: 1}\ngains: configs/gains.yaml\ncontroller: {zz: 1}\n"},
  };
  for (const Case& c : cases) {
    INFO(c.section->title);
    const std::string message = scenario_error(c.text);
    INFO(message);
    CHECK(message.find("zz: unknown key") != std::string::npos);
    CHECK(accepted_keys(message) == table_keys(*c.section));
  }
}

TEST_CASE("range messages come from the table's bounds", "[key_tables]") {
  CHECK(config::bounds_problem(config::above(0), -1, "-1") == "must be > 0 (got -1)");
  CHECK(config::bounds_problem(config::at_least(1), 0, "0") == "must be >= 1 (got 0)");
  CHECK(config::bounds_problem(config::kTiltBounds, 90, "90") ==
        "must lie in (-90, 90) degrees (got 90)");
  CHECK(config::bounds_problem(config::kTiltBounds, 89.5, "89.5").empty());
  const config::KeySpec* abort_tilt = config::find_key(config::kAbortSection, "max_tilt_deg");
  REQUIRE(abort_tilt != nullptr);
  CHECK(config::bounds_problem(abort_tilt->bounds, 0, "0") ==
        "must lie in (0, 180] degrees (got 0)");
  CHECK(config::bounds_problem(abort_tilt->bounds, 180, "180").empty());
}

TEST_CASE("every vector entry is 3 or 4 numbers and every name entry lists its enum's names",
          "[key_tables]") {
  const config::Section* sections[] = {
      &config::kScenarioSection,    &config::kVehicleSection,   &config::kGainsSection,
      &config::kSimSection,         &config::kAbortSection,     &config::kOutputSection,
      &config::kInitialSection,     &config::kReferenceSection, &config::kWaypointSection,
      &config::kAttitudeKeySection, &config::kOpenLoopSection,  &config::kControllerSection};
  for (const config::Section* s : sections) {
    for (const config::KeySpec& spec : s->keys) {
      INFO(s->title << "." << spec.key);
      if (spec.kind == config::ValueKind::kVector) CHECK((spec.length == 3 || spec.length == 4));
      if (spec.kind == config::ValueKind::kName) CHECK(!spec.names.empty());
      const bool nested = spec.kind == config::ValueKind::kMap ||
                          spec.kind == config::ValueKind::kMapList ||
                          spec.kind == config::ValueKind::kFileOrMap;
      CHECK(nested == (spec.section != nullptr));
    }
  }
  const config::KeySpec* integrator = config::find_key(config::kSimSection, "integrator");
  REQUIRE(integrator != nullptr);
  CHECK(std::vector<std::string_view>(integrator->names.begin(), integrator->names.end()) ==
        std::vector<std::string_view>{"euler", "rk4"});
}

TEST_CASE("the schema is generated from the tables", "[key_tables][schema]") {
  const std::string vehicle = config_schema_json(ConfigKind::kVehicle);
  CHECK(vehicle.rfind("{\n  \"$schema\": \"https://json-schema.org/draft/2020-12/schema\",\n", 0) ==
        0);
  CHECK(vehicle.find("\"required\": [\"mass\", \"gravity\", \"arm_length\", \"inertia\", "
                     "\"thrust_coefficient\", \"torque_coefficient\"]") != std::string::npos);
  CHECK(vehicle.find("\"additionalProperties\": false") != std::string::npos);
  CHECK(vehicle.find("\"description\": \"[kg] Mass m.\",\n      \"type\": \"number\",\n      "
                     "\"exclusiveMinimum\": 0\n") != std::string::npos);
  const std::string scenario = config_schema_json(ConfigKind::kScenario);
  CHECK(scenario.find("\"enum\": [\"euler\", \"rk4\"]") != std::string::npos);
  CHECK(scenario.find("\"enum\": [\"theorem\", \"trim\"]") != std::string::npos);
  CHECK(scenario.find("\"exclusiveMinimum\": -90,") != std::string::npos);
  CHECK(scenario.find("\"minItems\": 4,") != std::string::npos);
  CHECK(scenario.find("Checked by tiltsim, not by this schema: it must be a whole number of "
                      "steps of sim.dt") != std::string::npos);
  const std::string gains = config_schema_json(ConfigKind::kGains);
  CHECK(gains.back() == '\n');
  CHECK(gains.find("\"max_attitude_correction_deg\"") != std::string::npos);
}
