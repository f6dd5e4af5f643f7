// The simulation loop end to end through the library: the time grid and rows, equilibria that
// must hold (level hover, Theorem 1 with Km = 0), an open-loop schedule against its analytic
// solution, the paper's mission figures, determinism, and a run that fails.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/sim/simulation.hpp"
#include "tiltsim/sim/time_grid.hpp"

using namespace tiltsim;
using tiltsim::test::level_hover_speed;
using tiltsim::test::RecordedSample;
using tiltsim::test::RecordingSink;
using tiltsim::test::reference_vehicle;
using tiltsim::test::source_path;
using tiltsim::test::state_at_rest;
using tiltsim::test::vehicle_without_reaction_torque;

namespace {

const Integrator kAllIntegrators[] = {Integrator::kEuler, Integrator::kRk4};

Scenario shipped_scenario(const std::string& name) {
  return load_scenario(source_path("scenarios/" + name + ".yaml"));
}

struct Run {
  RunResult result;
  std::vector<RecordedSample> samples;
};

Run run(const Scenario& scenario) {
  RecordingSink sink;
  Run r;
  r.result = simulate(scenario, sink);
  r.samples = std::move(sink.samples);
  return r;
}

// An open-loop scenario holding one actuator command from t = 0.
Scenario open_loop_hold(const Vehicle& vehicle, const State& initial, const ActuatorValues& command,
                        double duration, Integrator integrator) {
  Scenario s;
  s.name = "test";
  s.vehicle = vehicle;
  s.sim.dt = 0.001;
  s.sim.duration = duration;
  s.sim.integrator = integrator;
  s.output.every = 10;
  s.initial = initial;
  s.control = OpenLoop{{OpenLoopKey{0.0, command}}};
  return s;
}

// Largest deviation of the recorded positions from `p` [m] and of the attitudes from `e` [rad].
double max_position_error(const std::vector<RecordedSample>& samples, const Eigen::Vector3d& p) {
  double worst = 0.0;
  for (const RecordedSample& s : samples) worst = std::max(worst, (s.state.p_WB - p).norm());
  return worst;
}
double max_attitude_error(const std::vector<RecordedSample>& samples, const Eigen::Quaterniond& q) {
  double worst = 0.0;
  for (const RecordedSample& s : samples) worst = std::max(worst, s.state.q_WB.angularDistance(q));
  return worst;
}

EulerAngles attitude_of(const RecordedSample& s) { return euler_from_quaternion(s.state.q_WB); }

// Eq. (14): sqrt(m g / (4 Kf cos(angle))).
double eq14_speed(const Vehicle& v, double angle) {
  return std::sqrt(v.mass * v.gravity / (4.0 * v.thrust_coefficient * std::cos(angle)));
}

}  // namespace

// ---- time grid and rows ----------------------------------------------------------------------

TEST_CASE("the time grid counts steps and gives t = k dt without accumulating",
          "[simulation][grid]") {
  CHECK(TimeGrid::steps_for(0.001, 12.0) == 12000);
  CHECK(TimeGrid::steps_for(0.001, 0.3) == 300);  // 0.3 / 0.001 = 299.99999999999994
  CHECK(TimeGrid::steps_for(0.002, 5.0) == 2500);
  CHECK(TimeGrid::steps_for(0.0007, 12.0) == -1);
  CHECK(TimeGrid::steps_for(0.001, 0.0005) == -1);  // less than one step
  const TimeGrid grid(0.001, 12000);
  CHECK(grid.time(0) == 0.0);
  CHECK(grid.time(3) == 0.003);  // 3 * 0.001 would be 0.0030000000000000001
  CHECK(grid.time(12000) == 12.0);
  for (long k : {1L, 7L, 999L, 4321L, 11999L})
    CHECK(grid.time(k) == static_cast<double>(k) / 1000.0);
  // dt not of the form 1/n: t = k dt, one rounding, no accumulation.
  const TimeGrid odd(0.0007, 100);
  CHECK(odd.time(100) == 100 * 0.0007);
}

TEST_CASE("rows come at t = 0, every dt, ... and always at t = duration", "[simulation][grid]") {
  Scenario s = shipped_scenario("hover");
  s.sim.duration = 1.0;
  s.output.every = 7;  // 1000 steps: rows at k = 0, 7, ..., 994, then the last at k = 1000
  const Run r = run(s);
  REQUIRE(r.samples.size() == 144);
  for (std::size_t j = 0; j + 1 < r.samples.size(); ++j) {
    CHECK(r.samples[j].t == static_cast<double>(7 * j) / 1000.0);
  }
  CHECK(r.samples.back().t == 1.0);
  CHECK(r.result.steps_completed == 1000);
  CHECK(r.result.t_end == 1.0);
  CHECK_FALSE(r.result.failure.has_value());
  for (const RecordedSample& sample : r.samples) CHECK(sample.has_reference);

  // The shipped hover: every 10 steps over 5 s, so 501 rows with t = j / 100.
  const Run h = run(shipped_scenario("hover"));
  REQUIRE(h.samples.size() == 501);
  CHECK(h.samples[123].t == 1.23);
  CHECK(h.samples.back().t == 5.0);
}

// ---- equilibria ----------------------------------------------------------------------------

TEST_CASE("the level hover scenario stays put", "[simulation][hover]") {
  // The run starts at rest on the reference at Eq. (7)'s speed, where the derivative is zero to
  // rounding (test_rigid_body.cpp): the residual thrust error is ~1 ulp of m g, ~1e-16 g, and the
  // controller holds it. Over 5 s even undamped growth of that residual, g 1e-16 T^2 / 2 ~ 1e-14 m,
  // is far inside 1e-12 m; measured: exactly 0 m and 0 rad with both integrators.
  for (Integrator integrator : kAllIntegrators) {
    Scenario s = shipped_scenario("hover");
    s.sim.integrator = integrator;
    const Run r = run(s);
    const double dp = max_position_error(r.samples, {0, 0, 1});
    const double da = max_attitude_error(r.samples, Eigen::Quaterniond::Identity());
    INFO(integrator_name(integrator)
         << ": position drift " << dp << " m, attitude drift " << da << " rad");
    CHECK(dp <= 1e-12);
    CHECK(da <= 1e-12);
    CHECK(r.result.metrics.final_position_error <= 1e-12);
    // The speeds stay at Eq. (7)'s w_h (to the controller's response to the residual).
    const double w_h = level_hover_speed(s.vehicle);
    for (int i = 0; i < 4; ++i)
      CHECK(r.samples.back().applied.rotor_speeds[i] == Approx(w_h).epsilon(1e-12));
  }
}

TEST_CASE(
    "Theorem 1 with Km = 0, open loop: roll phi with the pair at 2 phi and equal speeds holds "
    "for 5 s",
    "[simulation][theorem]") {
  // No controller: any imbalance would integrate into drift. The derivative is zero to ~1e-15
  // relative (test_rigid_body.cpp): a residual angular acceleration of ~eps l Kf w^2 / I ~ 1e-14
  // rad/s^2 turns the attitude by ~1e-13 rad in 5 s and the resulting sideways acceleration
  // (g times that) moves the body ~1e-13 m. Bounds of 1e-9 rad and 1e-9 m are 1e4 times that and
  // still 8 orders of magnitude below the drift with Km > 0 (next test). Measured: position drift
  // 0 m (10 deg) and 5.9e-15 m (-18 deg), attitude drift 0 rad, with both integrators.
  Vehicle v = vehicle_without_reaction_torque();
  for (double phi_deg : {10.0, -18.0}) {
    const double phi = deg_to_rad(phi_deg);
    ActuatorValues hold;
    hold.rotor_speeds.setConstant(eq14_speed(v, phi));
    hold.tilts = pair_tilts(2 * phi, 0);
    const State start = state_at_rest({0, 0, 1}, {phi, 0, 0});
    for (Integrator integrator : kAllIntegrators) {
      const Run r = run(open_loop_hold(v, start, hold, 5.0, integrator));
      const double dp = max_position_error(r.samples, start.p_WB);
      const double da = max_attitude_error(r.samples, start.q_WB);
      INFO("roll " << phi_deg << " deg, " << integrator_name(integrator) << ": position drift "
                   << dp << " m, attitude drift " << da << " rad");
      REQUIRE(r.samples.back().t == 5.0);
      CHECK(dp <= 1e-9);
      CHECK(da <= 1e-9);
      CHECK(attitude_of(r.samples.back()).roll == Approx(phi).margin(1e-9));
    }
  }
}

TEST_CASE("Theorem 2 with Km = 0, open loop: pitch theta with the pair at 2 theta holds for 5 s",
          "[simulation][theorem]") {
  // Same bounds and reasoning as Theorem 1's run. Measured: 5.9e-15 m, 0 rad.
  Vehicle v = vehicle_without_reaction_torque();
  const double theta = deg_to_rad(18.0);
  ActuatorValues hold;
  hold.rotor_speeds.setConstant(eq14_speed(v, theta));
  hold.tilts = pair_tilts(0, 2 * theta);
  const State start = state_at_rest({0, 0, 1}, {0, theta, deg_to_rad(40)});
  const Run r = run(open_loop_hold(v, start, hold, 5.0, Integrator::kEuler));
  INFO("position drift " << max_position_error(r.samples, start.p_WB) << " m");
  CHECK(max_position_error(r.samples, start.p_WB) <= 1e-9);
  CHECK(max_attitude_error(r.samples, start.q_WB) <= 1e-9);
}

TEST_CASE("with Km > 0 the same open-loop tilted hover does not hold", "[simulation][theorem]") {
  // The pair's reaction torques leave ~11 rad/s^2 about y at 18 deg roll (test_rigid_body.cpp):
  // within 0.5 s the attitude has turned by ~11 * 0.5^2 / 2 = 1.4 rad if nothing else acted;
  // asking for more than 0.1 rad is a safe lower bound of what must happen.
  const Vehicle v = reference_vehicle();
  const double phi = deg_to_rad(18.0);
  ActuatorValues hold;
  hold.rotor_speeds.setConstant(eq14_speed(v, phi));
  hold.tilts = pair_tilts(2 * phi, 0);
  const State start = state_at_rest({0, 0, 1}, {phi, 0, 0});
  const Run r = run(open_loop_hold(v, start, hold, 0.5, Integrator::kRk4));
  CHECK(max_attitude_error(r.samples, start.q_WB) > 0.1);
}

TEST_CASE("the open-loop climb follows the piecewise-constant-acceleration solution",
          "[simulation]") {
  // scenarios/open_loop_climb.yaml: level, untilted, equal speeds held 1 s each, so the vertical
  // acceleration is constant on each segment, a_i = 4 Kf w_i^2 / m - g, and the attitude stays
  // identity exactly. RK4 integrates constant acceleration exactly, the switches fall on grid
  // points (t = 1, 2 are k / 1000 exactly), so z and vz match the analytic solution to rounding:
  // 4000 steps, each adding ~eps |z| -> ~1e-12 m.
  const Scenario s = shipped_scenario("open_loop_climb");
  REQUIRE(s.sim.integrator == Integrator::kRk4);
  const Run r = run(s);
  const Vehicle& v = s.vehicle;
  const double speeds[] = {650.0, 620.61, 590.0};
  double z = 1.0, vz = 0.0;
  for (double w : speeds) {
    const double a = 4.0 * v.thrust_coefficient * w * w / v.mass - v.gravity;
    z += vz + 0.5 * a;  // 1 s per segment
    vz += a;
  }
  const double a_last = 4.0 * v.thrust_coefficient * 590.0 * 590.0 / v.mass - v.gravity;
  z += vz + 0.5 * a_last;  // the last entry holds from t = 2 to t = 4
  vz += a_last;
  const RecordedSample& last = r.samples.back();
  REQUIRE(last.t == 4.0);
  CHECK(last.state.p_WB.z() == Approx(z).margin(1e-10));
  CHECK(last.state.v_WB.z() == Approx(vz).margin(1e-10));
  CHECK(last.state.p_WB.x() == 0.0);
  CHECK(last.state.p_WB.y() == 0.0);
  CHECK(last.state.q_WB.coeffs() == Eigen::Quaterniond::Identity().coeffs());
  // Zero-order hold: the row at t = 1 already shows the entry that starts at t = 1.
  for (const RecordedSample& sample : r.samples) {
    const double expected = sample.t < 1.0 ? 650.0 : sample.t < 2.0 ? 620.61 : 590.0;
    CHECK(sample.applied.rotor_speeds[0] == expected);
  }
}

// ---- the paper's mission -------------------------------------------------------------------

TEST_CASE("the paper mission reaches the target with pitch, roll and yaw as measured",
          "[simulation][paper]") {
  // Figures measured with
  //   build/tiltsim run scenarios/paper_pitch18.yaml -o /tmp/p.csv
  //   python3 scripts/paper_metrics.py /tmp/p.csv
  // final position error 0.0569 m, pitch error at t = 12 s -1.696 deg, largest |roll| for
  // t >= 3 s 0.354 deg, largest |yaw| 0.859 deg, mean final rotor speed 635.34 rad/s against
  // Eq. (14)'s 636.38 (+2.37 % vs +2.54 % over Eq. (7)'s 620.61).
  // The bounds below are physical requirements, each above the measured figure by a stated
  // margin, so that they pass for any correct model and controller and fail for a broken one:
  //  - it reaches the target: within 0.1 m (measured 0.057; 0.1 m is under half the 0.225 m arm);
  //  - pitch ends within 2 deg of 18 deg (measured -1.70 deg: the equal-speed Theorem hover is
  //    not balanced when Km > 0, the PD settles with an offset; 2 deg leaves 0.3 deg of margin);
  //  - roll and yaw stay small after take-off: |roll| < 1 deg (measured 0.35), |yaw| < 1.5 deg
  //    (measured 0.86);
  //  - the tilted hover needs more speed, as Eq. (14) predicts: the final mean rotor speed lies
  //    within 0.5 % of Eq. (14)'s (measured -0.16 %) and at least 2 % above level hover (measured
  //    +2.37 %, predicted +2.54 %).
  const Scenario s = shipped_scenario("paper_pitch18");
  const Run r = run(s);
  REQUIRE_FALSE(r.result.failure.has_value());
  REQUIRE(r.samples.size() == 12001);
  const RecordedSample& last = r.samples.back();
  REQUIRE(last.t == 12.0);
  REQUIRE(last.has_reference);

  const double position_error = (last.state.p_WB - last.reference.p).norm();
  const double pitch_error_deg =
      rad_to_deg(attitude_of(last).pitch - last.reference.attitude.pitch);
  double max_roll_deg = 0.0, max_yaw_deg = 0.0;
  for (const RecordedSample& sample : r.samples) {
    if (sample.t < 3.0) continue;
    const EulerAngles e = attitude_of(sample);
    max_roll_deg = std::max(max_roll_deg, std::abs(rad_to_deg(e.roll)));
    max_yaw_deg = std::max(max_yaw_deg, std::abs(rad_to_deg(e.yaw)));
  }
  const double mean_speed = last.applied.rotor_speeds.mean();
  const double w_eq14 = eq14_speed(s.vehicle, last.reference.attitude.pitch);
  const double w_level = level_hover_speed(s.vehicle);
  INFO("final position error " << position_error << " m; pitch error " << pitch_error_deg
                               << " deg; max |roll| " << max_roll_deg << " deg; max |yaw| "
                               << max_yaw_deg << " deg; mean speed " << mean_speed
                               << " rad/s vs Eq. (14) " << w_eq14);
  CHECK(last.reference.p == Eigen::Vector3d(6.5, 0.3, 1.0));
  CHECK(last.reference.attitude.pitch == deg_to_rad(18.0));
  CHECK(position_error < 0.1);
  CHECK(r.result.metrics.final_position_error == position_error);
  CHECK(std::abs(pitch_error_deg) < 2.0);
  CHECK(max_roll_deg < 1.0);
  CHECK(max_yaw_deg < 1.5);
  CHECK(std::abs(mean_speed / w_eq14 - 1.0) < 0.005);
  CHECK(mean_speed / w_level - 1.0 > 0.02);
}

TEST_CASE("in the paper mission pitch follows the 0 -> 18 deg ramp", "[simulation][paper]") {
  // Between t = 1 s and 4 s the hover-attitude reference ramps at 6 deg/s while the vehicle climbs
  // vertically (no horizontal acceleration is commanded, so the reference is the commanded
  // pitch). A PD loop following a ramp lags by a bounded amount; require |pitch - reference|
  // < 2 deg throughout the ramp (measured 1.60 deg, while the Km imbalance builds up with the
  // tilt) and the reference itself to be linear.
  const Run r = run(shipped_scenario("paper_pitch18"));
  double worst_deg = 0.0;
  for (const RecordedSample& sample : r.samples) {
    if (sample.t < 1.0 || sample.t > 4.0) continue;
    CHECK(rad_to_deg(sample.reference.attitude.pitch) ==
          Approx(6.0 * (sample.t - 1.0)).margin(1e-12));
    worst_deg =
        std::max(worst_deg,
                 std::abs(rad_to_deg(attitude_of(sample).pitch - sample.reference.attitude.pitch)));
  }
  INFO("largest |pitch error| on the ramp " << worst_deg << " deg");
  CHECK(worst_deg < 2.0);
}

TEST_CASE("the roll hover scenario reaches and holds its 10 deg roll in place", "[simulation]") {
  // scenarios/roll_hover.yaml (Theorem 1's case, closed loop). Same physical requirements as the
  // paper mission: final roll within 2 deg of 10 deg, position held within 0.1 m (measured:
  // -0.26 deg and 0.017 m).
  const Run r = run(shipped_scenario("roll_hover"));
  const RecordedSample& last = r.samples.back();
  const double roll_error_deg = rad_to_deg(attitude_of(last).roll) - 10.0;
  double worst_position = 0.0;
  for (const RecordedSample& sample : r.samples)
    worst_position = std::max(worst_position, (sample.state.p_WB - sample.reference.p).norm());
  INFO("final roll error " << roll_error_deg << " deg; largest position error " << worst_position
                           << " m");
  CHECK(std::abs(roll_error_deg) < 2.0);
  CHECK(worst_position < 0.1);
  CHECK(last.applied.tilts[0] == Approx(deg_to_rad(20.0)).margin(deg_to_rad(2.0)));
  CHECK(last.applied.tilts[2] == -last.applied.tilts[0]);
}

TEST_CASE("the same scenario gives bitwise identical samples twice", "[simulation]") {
  const Scenario s = shipped_scenario("paper_pitch18");
  const Run a = run(s), b = run(s);
  REQUIRE(a.samples.size() == b.samples.size());
  bool identical = true;
  for (std::size_t i = 0; i < a.samples.size() && identical; ++i) {
    const RecordedSample &x = a.samples[i], &y = b.samples[i];
    identical =
        x.t == y.t && x.state.p_WB == y.state.p_WB && x.state.v_WB == y.state.v_WB &&
        x.state.q_WB.coeffs() == y.state.q_WB.coeffs() && x.state.w_WB_B == y.state.w_WB_B &&
        x.applied.rotor_speeds == y.applied.rotor_speeds && x.applied.tilts == y.applied.tilts;
  }
  CHECK(identical);
}

TEST_CASE("a vehicle changed after loading flies its own trims, as if loaded that way",
          "[simulation][trim]") {
  // The loader computed (and validated) the trims of the file's vehicle; the scenario keeps none,
  // so a program that changes the vehicle gets the trims of the changed one.
  Scenario changed = shipped_scenario("paper_pitch18_trim");
  const double mass = 1.05 * changed.vehicle.mass;  // [kg]
  changed.vehicle.mass = mass;
  const Scenario loaded =
      load_scenario(source_path("scenarios/paper_pitch18_trim.yaml"),
                    {Override{"--set vehicle.mass", "vehicle.mass", fmt::format("{}", mass)}});
  REQUIRE(loaded.vehicle.mass == mass);
  const Run a = run(changed), b = run(loaded);
  REQUIRE_FALSE(a.result.failure);
  REQUIRE(a.samples.size() == b.samples.size());
  bool identical = true;
  for (std::size_t i = 0; i < a.samples.size() && identical; ++i) {
    const RecordedSample &x = a.samples[i], &y = b.samples[i];
    identical =
        x.state.p_WB == y.state.p_WB && x.state.v_WB == y.state.v_WB &&
        x.state.q_WB.coeffs() == y.state.q_WB.coeffs() && x.state.w_WB_B == y.state.w_WB_B &&
        x.command.rotor_speeds == y.command.rotor_speeds && x.command.tilts == y.command.tilts;
  }
  CHECK(identical);
  CHECK(a.result.metrics.final_position_error == b.result.metrics.final_position_error);
  // 6e-5 m with the trims of the changed vehicle; the loaded vehicle's trims would leave 0.057 m.
  CHECK(a.result.metrics.final_position_error < 1e-3);
}

// ---- a failing run -------------------------------------------------------------------------

TEST_CASE("a run that turns non-finite stops, names t and the variable, and keeps earlier rows",
          "[simulation][failure]") {
  // Rotor speeds of 1e200 rad/s from t = 0.5 s: Kf w^2 overflows to inf, inf * 0 in the untilted
  // axis makes NaN in the horizontal force, and the first step from t = 0.5 s leaves v non-finite.
  const Vehicle v = reference_vehicle();
  Scenario s = open_loop_hold(v, state_at_rest({0, 0, 1}, {}), {}, 1.0, Integrator::kEuler);
  ActuatorValues hover;
  hover.rotor_speeds.setConstant(level_hover_speed(v));
  ActuatorValues absurd;
  absurd.rotor_speeds.setConstant(1e200);
  s.control = OpenLoop{{OpenLoopKey{0.0, hover}, OpenLoopKey{0.5, absurd}}};
  s.output.every = 1;

  const Run r = run(s);
  REQUIRE(r.result.failure.has_value());
  const RunFailure& f = *r.result.failure;
  CHECK(f.t == 0.501);
  CHECK(f.variable == "vx");  // the first non-finite component in CSV column order
  CHECK_FALSE(std::isfinite(f.value));
  CHECK(r.result.steps_completed == 500);
  CHECK(r.result.t_end == 0.5);
  // Rows k = 0 .. 500 were written; all hold finite states; the last shows the absurd command
  // that acts over [0.5, 0.501).
  REQUIRE(r.samples.size() == 501);
  CHECK(r.samples.back().t == 0.5);
  CHECK(r.samples.back().applied.rotor_speeds[0] == 1e200);
  for (const RecordedSample& sample : r.samples) {
    CHECK(sample.state.p_WB.allFinite());
    CHECK(sample.state.v_WB.allFinite());
  }
}

TEST_CASE("a closed loop with absurd gains fails cleanly instead of writing non-finite rows",
          "[simulation][failure]") {
  // Attitude gains 1e150 times the shipped ones turn a millimetre of error into rotor speeds
  // whose squares overflow: the run must stop with a named variable, every written row finite.
  // (Measured: it fails at t = 1.003 s in vx, when the pitch ramp starts.)
  Scenario s = shipped_scenario("paper_pitch18");
  ClosedLoop& c = std::get<ClosedLoop>(s.control);
  c.gains.kp_phi *= 1e150;
  c.gains.kp_theta *= 1e150;
  c.gains.kp_psi *= 1e150;
  const Run r = run(s);
  REQUIRE(r.result.failure.has_value());
  INFO("failed at t = " << r.result.failure->t << " in " << r.result.failure->variable);
  CHECK(r.result.failure->t > 0.0);
  CHECK(r.result.failure->t <= 12.0);
  CHECK_FALSE(r.result.failure->variable.empty());
  CHECK(r.samples.size() == static_cast<std::size_t>(r.result.steps_completed) + 1);
  for (const RecordedSample& sample : r.samples) {
    CHECK(sample.state.p_WB.allFinite());
    CHECK(sample.state.q_WB.coeffs().allFinite());
  }
}

TEST_CASE("given the duration, the grid ends exactly at it; every other time is still k dt",
          "[simulation][grid]") {
  // 40000 * 0.0003 = 11.999999999999998: the run's last row used to say so.
  const long steps = TimeGrid::steps_for(0.0003, 12.0);
  REQUIRE(steps == 40000);
  const TimeGrid grid(0.0003, steps, 12.0);
  const TimeGrid plain(0.0003, steps);
  CHECK(plain.time(steps) == 11.999999999999998);
  CHECK(grid.time(steps) == 12.0);
  for (long k : {0L, 1L, 999L, 20000L, 39999L}) CHECK(grid.time(k) == plain.time(k));
  // dt = 1/n: unchanged, N / n is the duration already.
  CHECK(TimeGrid(0.001, 12000, 12.0).time(12000) == TimeGrid(0.001, 12000).time(12000));
  // More than 2^53 steps cannot be counted: steps_for says -1 (the loader names it).
  CHECK(TimeGrid::steps_for(1e-6, 9007199256.0) == -1);
  CHECK(TimeGrid::steps_for(1.0, TimeGrid::kMaxSteps) == 9007199254740992L);
}
