// Overrides (overrides.hpp) applied to a scenario's YAML tree, validated by the strict loader, and
// the effective configuration (scenario_document.hpp).
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/scenario_document.hpp"
#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/config/overrides.hpp"
#include "tiltsim/core/error.hpp"

namespace {

using tiltsim::InputError;
using tiltsim::Override;

const std::string kSource = TILTSIM_SOURCE_DIR;
const std::string kPaper = kSource + "/scenarios/paper_pitch18.yaml";
const std::string kHover = kSource + "/scenarios/hover.yaml";

std::vector<Override> sets(std::initializer_list<const char*> texts) {
  std::vector<Override> out;
  for (const char* t : texts) out.push_back(tiltsim::parse_set_argument(t));
  return out;
}

// The message of the InputError `f` throws ("" if it does not throw).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A scratch file removed at the end of the scope.
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& name, const std::string& text)
      : path((tiltsim::test::scratch_root() / name).string()) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace

TEST_CASE("parse_set_argument splits at the first '=' and keeps the argument for messages") {
  const Override o = tiltsim::parse_set_argument("reference.waypoints[1].position=[0,0,a=b]");
  CHECK(o.key_path == "reference.waypoints[1].position");
  CHECK(o.value == "[0,0,a=b]");
  CHECK(o.argument == "--set reference.waypoints[1].position=[0,0,a=b]");
  CHECK(error_of([] { tiltsim::parse_set_argument("sim.dt"); }) ==
        "--set sim.dt: expected KEY=VALUE (e.g. --set sim.dt=0.002)");
  CHECK(error_of([] {
          tiltsim::parse_set_argument("=1");
        }).rfind("--set =1: expected KEY=VALUE", 0) == 0);
}

TEST_CASE("overrides reach scenario, vehicle-file and gains-file values") {
  const tiltsim::Scenario base = tiltsim::load_scenario(kPaper);
  const tiltsim::Scenario s = tiltsim::load_scenario(
      kPaper, sets({"sim.dt=0.002", "sim.integrator=rk4", "vehicle.mass=0.5", "gains.kp_phi=1500",
                    "initial.position=[1, 2, 3]", "reference.waypoints[1].t=2.5",
                    "reference.attitude[2].pitch_deg=10"}));
  CHECK(s.sim.dt == 0.002);
  CHECK(s.sim.integrator == tiltsim::Integrator::kRk4);
  CHECK(s.vehicle.mass == 0.5);
  CHECK(s.vehicle.gravity == base.vehicle.gravity);  // the rest of the vehicle file is kept
  const auto& c = std::get<tiltsim::ClosedLoop>(s.control);
  CHECK(c.gains.kp_phi == 1500.0);
  CHECK(c.gains.kd_phi == std::get<tiltsim::ClosedLoop>(base.control).gains.kd_phi);
  CHECK(s.initial.p_WB == Eigen::Vector3d(1, 2, 3));
  CHECK(c.reference.waypoints()[1].t == 2.5);
  CHECK(c.reference.attitude()[2].attitude.pitch == tiltsim::deg_to_rad(10.0));
}

TEST_CASE("an index equal to the length appends; missing maps are created") {
  const tiltsim::Scenario s = tiltsim::load_scenario(
      kHover,
      sets({"reference.waypoints[1]={t: 2, position: [0, 0, 3]}", "initial.velocity=[0, 0, 1]"}));
  const auto& w = std::get<tiltsim::ClosedLoop>(s.control).reference.waypoints();
  REQUIRE(w.size() == 2);
  CHECK(w[1].t == 2.0);
  CHECK(w[1].position == Eigen::Vector3d(0, 0, 3));
  CHECK(s.initial.v_WB == Eigen::Vector3d(0, 0, 1));
}

TEST_CASE("a later override of the same key wins") {
  const tiltsim::Scenario s =
      tiltsim::load_scenario(kHover, sets({"sim.dt=0.005", "sim.dt=0.002"}));
  CHECK(s.sim.dt == 0.002);
}

TEST_CASE("override errors name the argument, with the loader's key path and problem") {
  const auto load = [](std::initializer_list<const char*> texts) {
    return error_of([&] { tiltsim::load_scenario(kPaper, sets(texts)); });
  };
  CHECK(load({"gains.kp_phii=3"})
            .rfind("--set gains.kp_phii=3: gains.kp_phii: unknown key (did you mean 'kp_phi'? "
                   "expected one of: kp_x, ",
                   0) == 0);
  CHECK(load({"gains.kp_phi=-3"}) == "--set gains.kp_phi=-3: gains.kp_phi: must be >= 0 (got -3)");
  CHECK(load({"vehicle.mass=0"}) == "--set vehicle.mass=0: vehicle.mass: must be > 0 (got 0)");
  CHECK(
      load({"sim.integrator=rk5"}) ==
      "--set sim.integrator=rk5: sim.integrator: unknown integrator 'rk5' (expected: euler, rk4)");
  CHECK(load({"initial.position=[0, 0]"}) ==
        "--set initial.position=[0, 0]: initial.position: expected 3 numbers, got 2");
  // An error inside an overridden sequence is the override's.
  CHECK(load({"initial.position=[0, x, 0]"}) ==
        "--set initial.position=[0, x, 0]: initial.position[1]: expected a number, got 'x'");
  // A created map that is not a scenario key is blamed on the override that created it.
  CHECK(load({"foo.bar=1"}).rfind("--set foo.bar=1: foo: unknown key (expected one of: ", 0) == 0);
  // Path problems found while applying.
  CHECK(
      load({"reference.waypoints[9].t=1"}) ==
      "--set reference.waypoints[9].t=1: reference.waypoints: has 4 entries, so index 9 is out of "
      "range (indices 0..3; 4 appends)");
  CHECK(load({"sim.dt.x=1"}) ==
        "--set sim.dt.x=1: sim.dt: is the value '0.001', not a map (cannot set sim.dt.x)");
  CHECK(load({"initial.position[0].x=1"}) ==
        "--set initial.position[0].x=1: initial.position[0]: is the value '0.1', not a map (cannot "
        "set initial.position[0].x)");
  CHECK(load({"sim[0]=1"}) == "--set sim[0]=1: sim: is a map, not a sequence (cannot set sim[0])");
  CHECK(load({"a..b=1"}) == "--set a..b=1: bad key path 'a..b': expected a key at position 3");
  CHECK(load({"a[x]=1"}) ==
        "--set a[x]=1: bad key path 'a[x]': expected [N] with a whole number N");
  CHECK(load({"sim.dt=[1"}).rfind("--set sim.dt=[1: malformed value '[1': ", 0) == 0);
}

TEST_CASE("an error elsewhere keeps its file position and names the overrides of that section") {
  const std::string e = error_of([] { tiltsim::load_scenario(kPaper, sets({"sim.dt=0.0007"})); });
  // Line 8 of scenarios/paper_pitch18.yaml holds sim (line 1 is the yaml-language-server line).
  CHECK(e.rfind(kPaper + ":8:", 0) == 0);
  CHECK(e.find("sim.duration: must be a whole number of steps of sim.dt") != std::string::npos);
  const std::string suffix = " (with --set sim.dt=0.0007)";
  REQUIRE(e.size() > suffix.size());
  CHECK(e.substr(e.size() - suffix.size()) == suffix);
  // Overrides of other sections are not named.
  const std::string other = error_of([] {
    tiltsim::load_scenario(kPaper, sets({"gains.kp_x=1", "sim.dt=0.0007"}));
  });
  CHECK(other.find("gains.kp_x") == std::string::npos);
}

TEST_CASE("without overrides, errors are the plain file errors") {
  const TempFile bad("tiltsim_test_bad_sim.yaml",
                     "vehicle: " + kSource +
                         "/configs/vehicle.yaml\n"
                         "sim: {dt: -1, duration: 1}\nopen_loop:\n"
                         "  - {t: 0, rotor_speeds: [1, 1, 1, 1], tilt_deg: [0, 0, 0, 0]}\n");
  CHECK(error_of([&] { tiltsim::load_scenario(bad.path); }) ==
        bad.path + ":2:11: sim.dt: must be > 0 (got -1)");
}

TEST_CASE("replacing the vehicle file: its own errors stay located in it") {
  const TempFile vehicle("tiltsim_test_vehicle_bad.yaml",
                         "mass: -1\ngravity: 9.81\narm_length: 0.2\ninertia: [1, 1, 1]\n"
                         "thrust_coefficient: 1\ntorque_coefficient: 0\n");
  const std::string arg = "vehicle=" + vehicle.path;
  const std::string e =
      error_of([&] { tiltsim::load_scenario(kHover, {tiltsim::parse_set_argument(arg)}); });
  CHECK(e == vehicle.path + ":1:7: vehicle.mass: must be > 0 (got -1) (with --set " + arg + ")");
  const std::string missing =
      error_of([] { tiltsim::load_scenario(kHover, sets({"vehicle=/nonexistent/v.yaml"})); });
  CHECK(missing.rfind(
            "--set vehicle=/nonexistent/v.yaml: vehicle: '/nonexistent/v.yaml': cannot read", 0) ==
        0);
}

TEST_CASE("the effective configuration inlines vehicle and gains and loads to the same scenario") {
  const std::vector<Override> o =
      sets({"vehicle.mass=0.5", "gains.kp_x=5", "sim.dt=0.002", "initial.position=[0.2, 0, 0]"});
  const tiltsim::ScenarioDocument doc = tiltsim::load_scenario_document(kPaper, o);
  const tiltsim::Scenario direct = tiltsim::read_scenario(doc);
  const std::string yaml = tiltsim::effective_config_yaml(doc, {"test header"});
  CHECK(yaml.rfind("# test header\n", 0) == 0);
  CHECK(yaml.find("configs/") == std::string::npos);  // no file references left
  const TempFile dumped("tiltsim_test_effective.yaml", yaml);
  const tiltsim::Scenario replayed = tiltsim::load_scenario(dumped.path);
  CHECK(replayed.vehicle.mass == 0.5);
  CHECK(replayed.vehicle.inertia == direct.vehicle.inertia);
  CHECK(replayed.vehicle.thrust_coefficient == direct.vehicle.thrust_coefficient);
  CHECK(replayed.sim.dt == direct.sim.dt);
  CHECK(replayed.sim.duration == direct.sim.duration);
  CHECK(replayed.initial.p_WB == direct.initial.p_WB);
  const auto& a = std::get<tiltsim::ClosedLoop>(direct.control);
  const auto& b = std::get<tiltsim::ClosedLoop>(replayed.control);
  CHECK(b.gains.kp_x == 5.0);
  CHECK(b.gains.max_attitude_correction == a.gains.max_attitude_correction);
  REQUIRE(b.reference.waypoints().size() == a.reference.waypoints().size());
  for (std::size_t i = 0; i < a.reference.waypoints().size(); ++i) {
    CHECK(b.reference.waypoints()[i].t == a.reference.waypoints()[i].t);
    CHECK(b.reference.waypoints()[i].position == a.reference.waypoints()[i].position);
  }
}
