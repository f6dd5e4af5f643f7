// The per-step health check (divergence.hpp) and its use by the simulation loop.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "model_test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/simulation.hpp"

using namespace tiltsim;

namespace {

State tilted_about_x(double tilt_deg) {
  State s;
  s.q_WB = quaternion_from_euler({deg_to_rad(tilt_deg), 0.0, 0.0});
  return s;
}

}  // namespace

TEST_CASE(
    "a scenario file's abort limits default to 80 deg of tilt, 50 rad/s and 0.1 m below the start "
    "plane") {
  const AbortLimits limits = scenario_abort_defaults();
  CHECK(limits.max_tilt_deg == 80.0);
  CHECK(limits.max_rate == 50.0);
  CHECK(limits.min_altitude == -0.1);
}

TEST_CASE("default-constructed abort limits are off: only a non-finite state stops a run") {
  State tumbling;
  tumbling.p_WB.z() = -1e6;
  tumbling.w_WB_B = Eigen::Vector3d(1e6, -1e6, 1e6);
  tumbling.q_WB = quaternion_from_euler({3.0, 0.0, 0.0});
  CHECK_FALSE(AbortCheck(AbortLimits{}).check(tumbling, 0.0));
  tumbling.v_WB.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(AbortCheck(AbortLimits{}).check(tumbling, 0.0));
}

TEST_CASE("divergence() is the per-step check, for any state and limits") {
  // The pure function the loader uses on the initial state and AbortCheck, which the loop uses,
  // give the same verdict, field for field.
  State nan_state;
  nan_state.w_WB_B.y() = std::numeric_limits<double>::quiet_NaN();
  State fast;
  fast.w_WB_B.z() = -60.0;
  State low;
  low.p_WB.z() = -0.2;
  const std::vector<State> states = {
      State{}, tilted_about_x(79.9), tilted_about_x(80.1), tilted_about_x(180.0), nan_state, fast,
      low};
  for (const AbortLimits& limits : {scenario_abort_defaults(), AbortLimits{}}) {
    for (const State& s : states) {
      const auto pure = divergence(s, 2.5, limits);
      const auto per_step = AbortCheck(limits).check(s, 2.5);
      REQUIRE(pure.has_value() == per_step.has_value());
      if (pure) {
        CHECK(pure->t == per_step->t);
        CHECK(pure->variable == per_step->variable);
        CHECK(pure->limit_key == per_step->limit_key);
        CHECK(describe(*pure) == describe(*per_step));
      }
    }
  }
  CHECK(divergence(tilted_about_x(80.1), 0.0, scenario_abort_defaults())->variable ==
        "body_tilt_deg");
  CHECK_FALSE(divergence(State{}, 0.0, scenario_abort_defaults()));
}

TEST_CASE("a level, still state passes the check") {
  CHECK_FALSE(AbortCheck(scenario_abort_defaults()).check(State{}, 0.0));
}

TEST_CASE("body tilt beyond max_tilt_deg stops the run, naming the tilt in degrees") {
  const AbortCheck check(scenario_abort_defaults());
  CHECK_FALSE(check.check(tilted_about_x(79.9), 1.0));
  const auto failure = check.check(tilted_about_x(80.1), 1.5);
  REQUIRE(failure);
  CHECK(failure->t == 1.5);
  CHECK(failure->variable == "body_tilt_deg");
  // acos of 1 - 2 (qx^2 + qy^2) recovers the angle to ~1e-13 deg here (cos is not flat at 80 deg).
  CHECK(failure->value == Approx(80.1).margin(1e-9));
  CHECK(failure->limit_key == "sim.abort.max_tilt_deg");
  CHECK(failure->limit == 80.0);
  CHECK(describe(*failure).find("body_tilt_deg = 80.1") == 0);
}

TEST_CASE("the tilt from vertical does not depend on yaw, and pitch counts like roll") {
  const AbortCheck check(scenario_abort_defaults());
  State s;
  s.q_WB = quaternion_from_euler({0.0, deg_to_rad(85.0), deg_to_rad(120.0)});
  const auto failure = check.check(s, 0.0);
  REQUIRE(failure);
  CHECK(failure->value == Approx(85.0).margin(1e-9));
  s.q_WB = quaternion_from_euler({0.0, 0.0, deg_to_rad(179.0)});  // pure yaw: level
  CHECK_FALSE(check.check(s, 0.0));
}

TEST_CASE("max_tilt_deg = 180 switches the tilt check off, even upside down") {
  AbortLimits limits;
  limits.max_tilt_deg = 180.0;
  CHECK_FALSE(AbortCheck(limits).check(tilted_about_x(180.0), 0.0));
}

TEST_CASE("a body rate beyond max_rate stops the run, naming the axis") {
  const AbortCheck check(scenario_abort_defaults());
  State s;
  s.w_WB_B = {0.0, -50.5, 0.0};
  const auto failure = check.check(s, 2.0);
  REQUIRE(failure);
  CHECK(failure->variable == "q");
  CHECK(failure->value == -50.5);
  CHECK(failure->limit_key == "sim.abort.max_rate");
  CHECK(describe(*failure) == "|q| = 50.5 exceeds sim.abort.max_rate = 50");
  s.w_WB_B = {50.0, 0.0, -50.0};  // at the limit is allowed
  CHECK_FALSE(check.check(s, 2.0));
}

TEST_CASE("an altitude below min_altitude stops the run") {
  const AbortCheck check(scenario_abort_defaults());
  State s;
  s.p_WB = {0.0, 0.0, -0.25};
  const auto failure = check.check(s, 0.5);
  REQUIRE(failure);
  CHECK(failure->variable == "z");
  CHECK(describe(*failure) == "z = -0.25 is below sim.abort.min_altitude = -0.1");
}

TEST_CASE("a non-finite component is reported before any limit") {
  const AbortCheck check(scenario_abort_defaults());
  State s;
  s.p_WB = {0.0, 0.0, -5.0};  // also below min_altitude
  s.v_WB = {0.0, std::numeric_limits<double>::quiet_NaN(), 0.0};
  const auto failure = check.check(s, 0.25);
  REQUIRE(failure);
  CHECK(failure->variable == "vy");
  CHECK(failure->limit_key.empty());
  CHECK(describe(*failure) == "vy became non-finite (nan)");
}

TEST_CASE("a tumbling open-loop run stops at the tilt limit and keeps the rows before it") {
  // Rotor 2 faster than rotor 4: a constant roll torque (allocation.hpp), so the vehicle rolls
  // over within a second.
  const std::string text = R"(vehicle: ../configs/vehicle.yaml
sim: {dt: 0.001, duration: 5.0, abort: {max_tilt_deg: 60}}
initial: {position: [0, 0, 10]}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 700, 620, 540], tilt_deg: [0, 0, 0, 0]}
)";
  const Scenario scenario =
      load_scenario_text(text, std::string(TILTSIM_SOURCE_DIR) + "/scenarios/tumble.yaml");
  testing::RecordingSink sink;
  const RunResult result = simulate(scenario, sink);
  REQUIRE(result.failure);
  CHECK(result.failure->variable == "body_tilt_deg");
  CHECK(result.failure->value > 60.0);
  // One step of roll acceleration moves the tilt by well under a degree near the limit.
  CHECK(result.failure->value < 61.0);
  CHECK(result.failure->t < 5.0);
  // Every step up to the failure was written (every = 1), the failing state was not.
  REQUIRE_FALSE(sink.samples.empty());
  CHECK(sink.samples.back().t == result.t_end);
  CHECK(result.failure->t == Approx(result.t_end + 0.001).epsilon(1e-12));
  CHECK(static_cast<long>(sink.samples.size()) == result.steps_completed + 1);
}
