// Run metrics (metrics.hpp): accumulated figures checked against hand-computed values, and
// against a full run's CSV-independent invariants.
#include <catch2/catch.hpp>
#include <cmath>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/sim/metrics.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace {

using tiltsim::ActuatorValues;
using tiltsim::MetricsAccumulator;
using tiltsim::ReferenceSample;
using tiltsim::SettlingSpec;
using tiltsim::State;

State at(double x, double y, double z) {
  State s;
  s.p_WB = {x, y, z};
  return s;
}

ActuatorValues speeds(double w1, double w2, double w3, double w4) {
  ActuatorValues u;
  u.rotor_speeds = {w1, w2, w3, w4};
  return u;
}

// MetricsAccumulator::add with the attitude converted from the state, as simulate() passes the
// controller's (the open loop passes none, as it has no reference).
void add(MetricsAccumulator& m, double t, const State& state, const ActuatorValues& command,
         const ActuatorValues& applied, const ReferenceSample* reference, bool held) {
  m.add(t, state,
        reference != nullptr ? tiltsim::euler_from_quaternion(state.q_WB) : tiltsim::EulerAngles{},
        command, applied, reference, held);
}

class NullSink : public tiltsim::SampleSink {
 public:
  void write(const tiltsim::Sample&) override {}
};

}  // namespace

TEST_CASE(
    "settling starts at the end of the last reference change; band 2 % of its step, 1 cm floor") {
  using tiltsim::AttitudeKey;
  using tiltsim::Reference;
  using tiltsim::Waypoint;
  // The paper's schedule: position moves until 9 s (by (6.4, 0.25, 0)), attitude until 4 s.
  const Reference paper(
      {{0, {0.1, 0.05, 0}}, {3, {0.1, 0.05, 1}}, {4, {0.1, 0.05, 1}}, {9, {6.5, 0.3, 1}}},
      {AttitudeKey{0, {}}, AttitudeKey{1, {}}, AttitudeKey{4, {0, 0.3, 0}}});
  const SettlingSpec p = tiltsim::settling_spec(paper);
  CHECK(p.t_start == 9.0);
  CHECK(p.step == Approx(std::sqrt(6.4 * 6.4 + 0.25 * 0.25)).epsilon(1e-15));
  CHECK(p.band == Approx(0.02 * p.step).epsilon(1e-15));
  // Attitude change last, position held: the band is the 1 cm floor.
  const Reference roll({{0, {0, 0, 1}}},
                       {AttitudeKey{0, {}}, AttitudeKey{1, {}}, AttitudeKey{3, {0.17, 0, 0}}});
  const SettlingSpec r = tiltsim::settling_spec(roll);
  CHECK(r.t_start == 3.0);
  CHECK(r.step == 0.0);
  CHECK(r.band == 0.01);
  // A trailing waypoint equal to the previous one is no change.
  const Reference held({{0, {0, 0, 0}}, {2, {0, 0, 1}}, {5, {0, 0, 1}}}, {AttitudeKey{0, {}}});
  CHECK(tiltsim::settling_spec(held).t_start == 2.0);
  CHECK(tiltsim::settling_spec(Reference({{0, {0, 0, 1}}}, {AttitudeKey{0, {}}})).t_start == 0.0);
}

TEST_CASE("position errors: final, RMS and max with its time, over every sample") {
  MetricsAccumulator m(0.5, {}, SettlingSpec{0.0, 0.0, 0.01});
  const ReferenceSample ref;  // r_T = 0, level
  const ActuatorValues u = speeds(1, 1, 1, 1);
  add(m, 0.0, at(3, 4, 0), u, u, &ref, true);   // |e| = 5
  add(m, 0.5, at(0, 0, 12), u, u, &ref, true);  // 12
  add(m, 1.0, at(0, 0, 0), u, u, &ref, false);  // 0
  const tiltsim::RunMetrics r = m.finish();
  CHECK(r.samples == 3);
  CHECK(r.final_position_error == 0.0);
  CHECK(r.max_position_error == 12.0);
  CHECK(r.max_position_error_t == 0.5);
  CHECK(r.rms_position_error == Approx(std::sqrt((25.0 + 144.0) / 3.0)).epsilon(1e-15));
}

TEST_CASE("attitude errors per axis are wrapped before the absolute value") {
  MetricsAccumulator m(0.1, {}, SettlingSpec{});
  ReferenceSample ref;
  ref.attitude = {0.0, 0.1, tiltsim::deg_to_rad(179.0)};
  State s;
  s.q_WB = tiltsim::quaternion_from_euler({0.02, 0.05, tiltsim::deg_to_rad(-179.0)});
  add(m, 0.0, s, speeds(1, 1, 1, 1), speeds(1, 1, 1, 1), &ref, true);
  const tiltsim::RunMetrics r = m.finish();
  // 1e-12 rad: the round trip through the quaternion (a few ulps of each angle).
  CHECK(r.max_attitude_error.roll == Approx(0.02).margin(1e-12));
  CHECK(r.max_attitude_error.pitch == Approx(0.05).margin(1e-12));
  CHECK(r.max_attitude_error.yaw == Approx(tiltsim::deg_to_rad(2.0)).margin(1e-12));  // not 358 deg
}

TEST_CASE("the attitude errors use the attitude the caller passes (the controller's)") {
  ReferenceSample ref;
  State s;
  s.q_WB = tiltsim::quaternion_from_euler({0.02, 0.05, 0.3});
  // Given the state's own attitude, the same figures as converting it.
  MetricsAccumulator converted(0.1, {}, SettlingSpec{});
  MetricsAccumulator given(0.1, {}, SettlingSpec{});
  add(converted, 0.0, s, speeds(1, 1, 1, 1), speeds(1, 1, 1, 1), &ref, true);
  given.add(0.0, s, tiltsim::euler_from_quaternion(s.q_WB), speeds(1, 1, 1, 1), speeds(1, 1, 1, 1),
            &ref, true);
  CHECK(given.finish().max_attitude_error.yaw == converted.finish().max_attitude_error.yaw);
  CHECK(given.finish().max_attitude_error.roll == converted.finish().max_attitude_error.roll);
  // And it is that attitude, not the state's, that is measured.
  MetricsAccumulator other(0.1, {}, SettlingSpec{});
  other.add(0.0, s, {0.0, 0.0, -0.25}, speeds(1, 1, 1, 1), speeds(1, 1, 1, 1), &ref, true);
  CHECK(other.finish().max_attitude_error.yaw == 0.25);
  CHECK(other.finish().max_attitude_error.roll == 0.0);
}

TEST_CASE("settling time: from t_start until the error stays inside the band for good") {
  const ReferenceSample ref;
  const SettlingSpec spec{1.0, 0.0, 0.01};
  const double errors[] = {0.5, 0.02, 0.005, 0.02, 0.009, 0.001, 0.0};  // t = 0 .. 3 by 0.5
  MetricsAccumulator m(0.5, {}, spec);
  const ActuatorValues u = speeds(1, 1, 1, 1);
  for (int k = 0; k < 7; ++k) add(m, 0.5 * k, at(errors[k], 0, 0), u, u, &ref, k < 6);
  // Inside at 1.0, out at 1.5, inside from 2.0 on: settled 1.0 s after t_start.
  CHECK(m.finish().settling_time == 1.0);

  MetricsAccumulator never(0.5, {}, spec);
  add(never, 0.0, at(0, 0, 0), u, u, &ref, true);
  add(never, 1.0, at(0.02, 0, 0), u, u, &ref, false);  // outside at the end
  CHECK_FALSE(never.finish().settling_time.has_value());

  MetricsAccumulator early(0.5, {}, SettlingSpec{5.0, 0.0, 0.01});  // run ends before t_start
  add(early, 0.0, at(0, 0, 0), u, u, &ref, false);
  CHECK_FALSE(early.finish().settling_time.has_value());
}

TEST_CASE("rotor speeds: the maximum applied, and the time with any rotor's command clamped") {
  MetricsAccumulator m(0.001, tiltsim::RotorSpeedLimits{0.0, 700.0}, std::nullopt);
  // command, then applied (clamped into [0, 700] as the actuators would)
  add(m, 0.000, State{}, speeds(600, -5, 600, 0), speeds(600, 0, 600, 0), nullptr, true);  // counts
  add(m, 0.001, State{}, speeds(650, 0, 690, 610), speeds(650, 0, 690, 610), nullptr,
      true);  // on the bound, not beyond
  add(m, 0.002, State{}, speeds(750, 620, 690, 610), speeds(700, 620, 690, 610), nullptr,
      true);  // counts
  add(m, 0.003, State{}, speeds(-1, 0, 0, 0), speeds(0, 0, 0, 0), nullptr,
      false);  // acts over no step
  const tiltsim::RunMetrics r = m.finish();
  CHECK(r.max_rotor_speed == 700.0);
  CHECK(r.max_rotor_speed_t == 0.002);
  CHECK(r.time_at_rotor_limit == 0.002);  // two steps of 1 ms, exactly k / 1000
  CHECK_FALSE(r.has_reference);
  CHECK(tiltsim::rotor_speed_limits(tiltsim::Vehicle{}).min == 0.0);
  CHECK(std::isinf(tiltsim::rotor_speed_limits(tiltsim::Vehicle{}).max));
}

TEST_CASE("simulate fills the metrics; a failed run has no settling time") {
  const std::string paper = std::string(TILTSIM_SOURCE_DIR) + "/scenarios/paper_pitch18.yaml";
  NullSink sink;
  const tiltsim::RunResult ok = tiltsim::simulate(tiltsim::load_scenario(paper), sink);
  CHECK(ok.metrics.samples == 12001);
  CHECK(ok.metrics.has_reference);
  CHECK(ok.metrics.max_position_error >= ok.metrics.rms_position_error);
  CHECK(ok.metrics.rms_position_error > 0.0);
  CHECK(ok.metrics.settling.t_start == 9.0);
  CHECK(ok.metrics.settling_time.has_value());
  CHECK(ok.metrics.max_rotor_speed > 620.0);  // above the level hover speed of Eq. (7)

  long calls = 0;
  double last_t = -1.0;
  const tiltsim::RunResult failed = tiltsim::simulate(
      tiltsim::load_scenario(paper, {tiltsim::parse_set_argument("gains.kp_theta=200000")}), sink,
      [&](double t, double duration) {
        ++calls;
        last_t = t;
        CHECK(duration == 12.0);
      });
  REQUIRE(failed.failure.has_value());
  CHECK_FALSE(failed.metrics.settling_time.has_value());
  CHECK(failed.metrics.samples == failed.steps_completed + 1);
  // Progress every kProgressInterval steps, from t = 0.
  CHECK(calls == failed.steps_completed / tiltsim::kProgressInterval + 1);
  CHECK(last_t <= failed.t_end);
}
