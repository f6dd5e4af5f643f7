// The full-pose controller (controller.law: full_pose, docs/control.md §2) on its shipped
// scenarios, ideal actuators, forward Euler, dt = 1 ms: the figures issue 12 asks for and README
// reports. Every figure is measured on every step (output.every = 1 in each scenario).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/config/loader.hpp"

using namespace tiltsim;

namespace {

struct Flight {
  RunResult result;
  std::vector<testing::Recorded> samples;
};

Flight fly(const std::string& name) {
  const Scenario s = load_scenario(testing::source_path("scenarios/" + name + ".yaml"));
  REQUIRE(std::get<ClosedLoop>(s.control).law == ControlLaw::kFullPose);
  REQUIRE(s.sim.integrator == Integrator::kEuler);
  REQUIRE(s.sim.dt == 0.001);
  REQUIRE(s.output.every == 1);
  testing::RecordingSink sink;
  Flight f{simulate(s, sink), {}};
  f.samples = std::move(sink.samples);
  REQUIRE_FALSE(f.result.failure.has_value());
  REQUIRE(f.result.t_end == s.sim.duration);
  return f;
}

// [deg] rotation angle between the attitude and the schedule at a sample (the summary's
// max_attitude_error_deg, metrics.hpp): 2 atan2(|vec q_e|, |w q_e|), q_e = q_ref^-1 q_WB.
double attitude_error_deg(const testing::Recorded& r) {
  const Eigen::Quaterniond e =
      quaternion_from_euler(r.reference.attitude).conjugate() * r.state.q_WB;
  return rad_to_deg(2.0 * std::atan2(e.vec().norm(), std::abs(e.w())));
}

}  // namespace

// Tolerances: the figures are the targets, not the measured values, which lie well inside
// them (measured, README: 0.056 deg after t = 1 s, the peak a few ms after the ramp's start, where
// the schedule's rate steps from 0 to 6 deg/s and the attitude loop (wn = 40 rad/s) catches up;
// final position error 1e-9 m). The only error left is the Euler step's (O(dt)) and the PD's
// transient, both deterministic: no spread to allow for.
TEST_CASE("full pose flies the paper mission: attitude within 0.1 deg after 1 s, 1 mm at the end",
          "[verification][full_pose]") {
  const Flight f = fly("fullpose_paper_pitch18");
  double worst = 0.0;  // [deg] after t = 1 s
  for (const auto& r : f.samples) {
    if (r.t >= 1.0) worst = std::max(worst, attitude_error_deg(r));
  }
  INFO("largest attitude error after t = 1 s: " << worst << " deg");
  CHECK(worst <= 0.1);
  CHECK(f.result.metrics.final_position_error <= 1e-3);
  CHECK(f.result.metrics.time_allocation_saturated == 0.0);
  // The pitch follows its schedule while the vehicle translates: 18 deg held at the end.
  CHECK(rad_to_deg(euler_from_quaternion(f.samples.back().state.q_WB).pitch) ==
        Approx(18.0).margin(0.01));
}

TEST_CASE("full pose holds roll 30, pitch 30 at a fixed position: 1 mm and 0.01 deg at the end",
          "[verification][full_pose]") {
  const Flight f = fly("fullpose_hover_30_30");
  const testing::Recorded& last = f.samples.back();
  CHECK(rad_to_deg(last.reference.attitude.roll) == Approx(30.0));
  CHECK(rad_to_deg(last.reference.attitude.pitch) == Approx(30.0));
  CHECK((last.state.p_WB - last.reference.p).norm() <= 1e-3);
  CHECK(attitude_error_deg(last) <= 0.01);
  // Outside the paired-tilt envelope (19.47 deg, docs/trim.md): the tilts are not paired.
  const RotorVector& tilts = last.applied.tilts;
  CHECK(std::abs(tilts[2] + tilts[0]) > deg_to_rad(1.0));
}

TEST_CASE("full pose translates with the body level: |roll|, |pitch| <= 0.1 deg throughout",
          "[verification][full_pose]") {
  const Flight f = fly("fullpose_translate_level");
  double worst_roll = 0.0, worst_pitch = 0.0;  // [deg]
  double distance = 0.0;                       // [m] horizontal, start to end
  for (const auto& r : f.samples) {
    const EulerAngles e = euler_from_quaternion(r.state.q_WB);
    worst_roll = std::max(worst_roll, std::abs(rad_to_deg(e.roll)));
    worst_pitch = std::max(worst_pitch, std::abs(rad_to_deg(e.pitch)));
  }
  const Eigen::Vector3d d = f.samples.back().state.p_WB - f.samples.front().state.p_WB;
  distance = std::hypot(d.x(), d.y());
  INFO("largest |roll| " << worst_roll << " deg, |pitch| " << worst_pitch << " deg");
  CHECK(worst_roll <= 0.1);
  CHECK(worst_pitch <= 0.1);
  CHECK(distance >= 3.0);
  CHECK(f.result.metrics.final_position_error <= 1e-3);
}

TEST_CASE("full pose holds its position while the pitch swings between +-30 deg",
          "[verification][full_pose]") {
  const Flight f = fly("fullpose_attitude_sweep");
  double low = 0.0, high = 0.0;  // [deg] pitch reached
  double worst_position = 0.0;   // [m] after the take-off (t >= 3 s)
  for (const auto& r : f.samples) {
    const double pitch = rad_to_deg(euler_from_quaternion(r.state.q_WB).pitch);
    low = std::min(low, pitch);
    high = std::max(high, pitch);
    if (r.t >= 3.0)
      worst_position = std::max(worst_position, (r.state.p_WB - r.reference.p).norm());
  }
  // The schedule reaches +-30 deg; the attitude loop follows it within 0.5 deg (summary figure
  // max_attitude_error_deg: 0.42 deg at the segment corners, where the rate steps by 15 deg/s).
  CHECK(high == Approx(30.0).margin(0.5));
  CHECK(low == Approx(-30.0).margin(0.5));
  CHECK(rad_to_deg(f.result.metrics.max_attitude_angle_error) <= 0.5);
  CHECK(worst_position <= 1e-3);
}

TEST_CASE("full pose flies the paper mission on the actuated vehicle",
          "[verification][full_pose]") {
  // Lags, limits and rotor inertia the controller does not model: it must fly to the end and
  // arrive; the figures are reported in README, not pinned here.
  const Scenario s =
      load_scenario(testing::source_path("scenarios/fullpose_paper_pitch18_actuated.yaml"));
  testing::RecordingSink sink;
  const RunResult r = simulate(s, sink);
  CHECK_FALSE(r.failure.has_value());
  CHECK(r.t_end == s.sim.duration);
  CHECK(r.metrics.final_position_error < 0.01);
}

// In a steady crosswind W through the linear drag C (docs/model.md Eq. (W2)) the position loop, a
// PD without integral action (docs/control.md (C10)), settles where its proportional force meets
// the drag: m kp_y e_y = C_y W, so e_y = C_y W / (m kp_y) downwind, exactly (the reference is
// held after t = 3 s and the vehicle is at rest at the end, where the drag is C_y W). The attitude
// loop does not see the wind: roll 30, pitch 30 held as in still air.
TEST_CASE(
    "full pose at roll 30, pitch 30 in a 5 m/s crosswind: the PD's steady offset, attitude "
    "held",
    "[verification][full_pose][wind]") {
  const Scenario s =
      load_scenario(testing::source_path("scenarios/fullpose_hover_30_30_crosswind.yaml"));
  const Flight f = fly("fullpose_hover_30_30_crosswind");
  const testing::Recorded& last = f.samples.back();
  const double offset =
      s.vehicle.linear_drag.y() * s.wind.mean.y() /
      (s.vehicle.mass * std::get<ClosedLoop>(s.control).full_pose_gains.kp_position.y());
  CHECK(last.state.p_WB.y() - last.reference.p.y() == Approx(offset).epsilon(1e-6));
  CHECK(std::abs(last.state.p_WB.x() - last.reference.p.x()) <= 1e-6);
  CHECK(std::abs(last.state.p_WB.z() - last.reference.p.z()) <= 1e-6);
  CHECK(attitude_error_deg(last) <= 0.01);
  CHECK(f.result.max_wind_speed == Approx(5.0));
}
