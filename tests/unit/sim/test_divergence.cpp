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

// ---- the limits of issue-11 class 3: speed, distance, tilt domain, row values, impact
// ------------

TEST_CASE("scenario defaults: 100 m/s, 10 km from the origin, 3 m/s at ground contact") {
  const AbortLimits limits = scenario_abort_defaults();
  CHECK(limits.max_speed == 100.0);
  CHECK(limits.max_distance == 10'000.0);
  CHECK(limits.max_impact_speed == 3.0);
  const AbortLimits off;
  CHECK(std::isinf(off.max_speed));
  CHECK(std::isinf(off.max_distance));
  CHECK(std::isinf(off.max_impact_speed));
}

TEST_CASE("a speed or a distance beyond its limit stops the run, even when finite but absurd") {
  const AbortCheck check(scenario_abort_defaults());
  State s;
  s.v_WB = {60.0, 0.0, -80.0};  // |v| = 100: at the limit is allowed
  CHECK_FALSE(check.check(s, 1.0));
  s.v_WB.z() = -80.01;
  auto failure = check.check(s, 1.0);
  REQUIRE(failure);
  CHECK(failure->variable == "speed");
  CHECK(failure->limit_key == "sim.abort.max_speed");
  CHECK(failure->value == Approx(100.008).epsilon(1e-6));
  State far;
  far.p_WB = {0.0, 0.0, 5e294};  // the issue's runaway: finite, so the finite check lets it pass
  failure = check.check(far, 2.0);
  REQUIRE(failure);
  CHECK(failure->variable == "distance");
  CHECK(failure->value == 5e294);
  CHECK(describe(*failure) == "distance = 5e+294 exceeds sim.abort.max_distance = 10000");
  far.p_WB = {0.0, 1e200, 1e200};  // the squared norm overflows; the reported norm does not
  failure = check.check(far, 2.0);
  REQUIRE(failure);
  CHECK(failure->value == Approx(std::sqrt(2.0) * 1e200));
  CHECK(divergence(far, 2.0, scenario_abort_defaults())->variable == "distance");
}

TEST_CASE("an applied tilt at or beyond 90 deg is outside the model's domain, with any limits") {
  for (const AbortLimits& limits : {scenario_abort_defaults(), AbortLimits{}}) {
    const AbortCheck check(limits);
    ActuatorValues applied;
    applied.tilts[2] = deg_to_rad(89.9);
    CHECK_FALSE(check.check_row(applied, applied, 0.0));
    applied.tilts[2] = -kTiltDomain;
    const auto failure = check.check_row(ActuatorValues{}, applied, 0.5);
    REQUIRE(failure);
    CHECK(failure->variable == "tilt3_deg");
    CHECK(failure->value == -90.0);
    CHECK(failure->limit_key == kTiltDomainLimit);
    CHECK(describe(*failure).find(
              "tilt3_deg = -90 is outside the model's tilt domain (-90, 90) deg") == 0);
    // A NaN tilt is reported as not finite, not as outside the domain.
    applied.tilts[2] = std::numeric_limits<double>::quiet_NaN();
    CHECK(check.check_row(ActuatorValues{}, applied, 0.5)->limit_key.empty());
  }
}

TEST_CASE("a row's command and applied actuators: finite as written, applied tilts in the domain") {
  const AbortCheck check(AbortLimits{});
  ActuatorValues command;
  ActuatorValues applied;
  command.rotor_speeds.setConstant(620.0);
  applied = command;
  CHECK_FALSE(check.check_row(command, applied, 0.0));
  // A finite command tilt whose degrees overflow: the CSV would hold inf.
  command.tilts[1] = -1e307;
  auto failure = check.check_row(command, applied, 1.128);
  REQUIRE(failure);
  CHECK(failure->variable == "tilt2_cmd_deg");
  CHECK(std::isinf(failure->value));
  CHECK(failure->limit_key.empty());
  CHECK(describe(*failure) == "tilt2_cmd_deg became non-finite (-inf)");
  // A commanded tilt beyond 90 deg but finite is clamped by the servo limits: not a failure.
  command.tilts[1] = deg_to_rad(120.0);
  CHECK_FALSE(check.check_row(command, applied, 0.0));
  command.tilts[1] = 0.0;
  command.rotor_speeds[3] = std::numeric_limits<double>::infinity();
  REQUIRE(check.check_row(command, applied, 0.0));
  CHECK(check.check_row(command, applied, 0.0)->variable == "w4_cmd");
  command.rotor_speeds[3] = 620.0;
  applied.rotor_speeds[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(check.check_row(command, applied, 0.0)->variable == "w1");
  applied.rotor_speeds[0] = 620.0;
  applied.tilts[3] = deg_to_rad(33641.0);  // the issue's tilt
  failure = check.check_row(command, applied, 0.0);
  REQUIRE(failure);
  CHECK(failure->variable == "tilt4_deg");
  CHECK(failure->limit_key == kTiltDomainLimit);
}

TEST_CASE("a ground contact faster than max_impact_speed stops the run") {
  const AbortCheck check(scenario_abort_defaults());
  CHECK_FALSE(check.check_impact(3.0, 1.0));  // at the limit is allowed
  const auto failure = check.check_impact(19.6, 2.02);
  REQUIRE(failure);
  CHECK(failure->t == 2.02);
  CHECK(failure->variable == "impact_speed");
  CHECK(describe(*failure) == "impact_speed = 19.6 exceeds sim.abort.max_impact_speed = 3");
  CHECK_FALSE(AbortCheck(AbortLimits{}).check_impact(1e300, 0.0));
}

TEST_CASE("a free fall from 20 m hits the ground at about 19.8 m/s and stops the run") {
  const std::string text = R"(vehicle: ../configs/vehicle.yaml
sim: {dt: 0.001, duration: 3.0}
initial: {position: [0, 0, 20]}
open_loop:
  - {t: 0.0, rotor_speeds: [0, 0, 0, 0], tilt_deg: [0, 0, 0, 0]}
)";
  const std::string path = std::string(TILTSIM_SOURCE_DIR) + "/scenarios/fall.yaml";
  testing::RecordingSink sink;
  const RunResult result = simulate(load_scenario_text(text, path), sink);
  REQUIRE(result.failure);
  CHECK(result.failure->variable == "impact_speed");
  // v = sqrt(2 g h) = 19.81 m/s for h = 20 m, g = 9.81 m/s^2; Euler at 1 ms is within 0.1 %.
  REQUIRE(result.impact_speed);
  CHECK(*result.impact_speed == Approx(std::sqrt(2.0 * 9.81 * 20.0)).epsilon(1e-3));
  CHECK(result.t_last_row == sink.samples.back().t);
  CHECK(sink.samples.back().state.p_WB.z() > 0.0);
  // Raised, the limit lets the vehicle rest on the ground: exit 0, the impact still reported.
  Scenario raised = load_scenario_text(text, path);
  raised.sim.abort.max_impact_speed = 50.0;
  testing::RecordingSink sink2;
  const RunResult rest = simulate(raised, sink2);
  CHECK_FALSE(rest.failure);
  CHECK(rest.impact_speed == result.impact_speed);
  CHECK(sink2.samples.back().state.p_WB.z() == 0.0);
  // A run that never touches the ground reports no impact speed.
  Scenario hover = load_scenario_text(text, path);
  hover.initial.p_WB.z() = 1e3;
  hover.sim.duration = 0.1;
  testing::RecordingSink sink3;
  CHECK_FALSE(simulate(hover, sink3).impact_speed);
}
