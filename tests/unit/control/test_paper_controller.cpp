// The paper's PD controller and the Theorem 1-2 hover operating point: the output at the hover
// reference, the signs of the position, altitude, yaw and rate corrections, the bound on the
// attitude correction, and Eq. (14).
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/model/allocation.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::kEps;
using tiltsim::test::level_hover_speed;
using tiltsim::test::max_abs_diff;
using tiltsim::test::reference_vehicle;
using tiltsim::test::state_at_rest;
using tiltsim::test::str;

namespace {

// The gains of configs/gains.yaml, built in code so that these tests do not depend on the loader.
Gains shipped_gains() {
  Gains g;
  g.kp_x = 6.0;
  g.kd_x = 4.4;
  g.kp_y = 6.0;
  g.kd_y = 4.4;
  g.kp_z = 8.0;
  g.kd_z = 5.0;
  g.kp_phi = 2000.0;
  g.kd_phi = 120.0;
  g.kp_theta = 2000.0;
  g.kd_theta = 120.0;
  g.kp_psi = 3000.0;
  g.kd_psi = 350.0;
  g.kp_phi_h = 0.5;
  g.kd_phi_h = 0.05;
  g.kp_theta_h = 0.5;
  g.kd_theta_h = 0.05;
  g.max_attitude_correction = deg_to_rad(25.0);
  return g;
}

// A hover reference at `position` and `attitude`, not moving.
ReferenceSample hover_reference(const Eigen::Vector3d& position, const EulerAngles& attitude) {
  ReferenceSample r;
  r.p = position;
  r.attitude = attitude;
  return r;
}

struct Case {
  Vehicle vehicle = reference_vehicle();
  Gains gains = shipped_gains();
  ReferenceSample reference;
  ActuatorValues hover;

  explicit Case(const EulerAngles& attitude) {
    reference = hover_reference({0.1, 0.05, 1.0}, attitude);
    hover = theorem_hover(vehicle, attitude);
  }
  ControlOutput run(const State& s) const {
    return paper_controller(vehicle, gains, reference, hover, s);
  }
  State at_reference() const { return state_at_rest(reference.p, reference.attitude); }
};

// Eq. (14): sqrt(m g / (4 Kf cos(theta_i / 2))), theta_i the tilt of the tilted pair.
double eq14_speed(const Vehicle& v, double tilt) {
  return std::sqrt(v.mass * v.gravity / (4.0 * v.thrust_coefficient * std::cos(tilt / 2.0)));
}

// A state at the reference attitude turned into a quaternion and back differs from the reference
// by the Euler round trip (<= 1e-15 rad, see test_frames.cpp); the largest attitude gain
// (3000 (rad/s)/rad) turns that into <= 3e-12 rad/s, and kp_h = 0.5 into <= 5e-16 rad.
constexpr double kSpeedTol = 1e-11;  // [rad/s]
constexpr double kTiltTol = 1e-14;   // [rad]

}  // namespace

TEST_CASE("theorem_hover is Eq. (7) level and Eq. (14) for pure roll and pure pitch",
          "[controller][hover]") {
  const Vehicle v = reference_vehicle();
  const ActuatorValues level = theorem_hover(v, {});
  CHECK(level.rotor_speeds == Eigen::Vector4d::Constant(level_hover_speed(v)));
  CHECK(level.tilts == Eigen::Vector4d::Zero());
  for (double deg : {-30.0, -10.0, 5.0, 18.0, 40.0}) {
    const double a = deg_to_rad(deg);
    INFO(deg << " deg");
    // c = e_z . R_WB mean(a_i) is cos(a) to a few ulp, so w_h agrees to ~2 eps relative.
    const ActuatorValues roll = theorem_hover(v, {a, 0, 0});
    CHECK(roll.tilts == Eigen::Vector4d(2 * a, 0, -2 * a, 0));
    for (int i = 0; i < 4; ++i)
      CHECK(roll.rotor_speeds[i] == Approx(eq14_speed(v, 2 * a)).epsilon(8 * kEps));
    const ActuatorValues pitch = theorem_hover(v, {0, a, 0});
    CHECK(pitch.tilts == Eigen::Vector4d(0, 2 * a, 0, -2 * a));
    for (int i = 0; i < 4; ++i)
      CHECK(pitch.rotor_speeds[i] == Approx(eq14_speed(v, 2 * a)).epsilon(8 * kEps));
    // Heading does not matter.
    const ActuatorValues yawed = theorem_hover(v, {0, a, deg_to_rad(70)});
    CHECK(max_abs_diff(yawed.rotor_speeds, pitch.rotor_speeds) <= 8 * kEps * pitch.rotor_speeds[0]);
  }
}

TEST_CASE("hover mode names", "[controller][hover]") {
  CHECK(hover_mode_from_name("theorem") == HoverMode::kTheorem);
  CHECK(hover_mode_name(HoverMode::kTheorem) == "theorem");
  CHECK_FALSE(hover_mode_from_name("Theorem").has_value());
  CHECK_FALSE(hover_mode_from_name("").has_value());
}

TEST_CASE(
    "at rest on a level hover reference the controller outputs the hover operating point "
    "exactly",
    "[controller]") {
  const Case c(euler_deg(0, 0, 0));
  const ControlOutput out = c.run(c.at_reference());
  CHECK(out.command.rotor_speeds == c.hover.rotor_speeds);
  CHECK(out.command.tilts == c.hover.tilts);
  CHECK(out.attitude_des.roll == 0.0);
  CHECK(out.attitude_des.pitch == 0.0);
  CHECK(out.attitude_des.yaw == 0.0);
}

TEST_CASE(
    "at rest on a tilted hover reference the controller outputs the hover operating point "
    "to rounding",
    "[controller]") {
  for (const EulerAngles& e : {euler_deg(0, 18, 0), euler_deg(10, 0, 0), euler_deg(0, -12, 135)}) {
    const Case c(e);
    const ControlOutput out = c.run(c.at_reference());
    INFO("roll " << e.roll << " pitch " << e.pitch << " yaw " << e.yaw << ": speeds "
                 << str(out.command.rotor_speeds) << " hover " << str(c.hover.rotor_speeds));
    CHECK(max_abs_diff(out.command.rotor_speeds, c.hover.rotor_speeds) <= kSpeedTol);
    CHECK(max_abs_diff(out.command.tilts, c.hover.tilts) <= kTiltTol);
    // No position error: the commanded attitude is the hover attitude itself.
    CHECK(out.attitude_des.roll == e.roll);
    CHECK(out.attitude_des.pitch == e.pitch);
    CHECK(out.attitude_des.yaw == e.yaw);
  }
}

TEST_CASE("a position error in +x at yaw 0 commands a positive pitch correction (w3 > w1)",
          "[controller]") {
  const Case c(euler_deg(0, 0, 0));
  State s = c.at_reference();
  const double dx = 0.1;
  s.p_WB.x() -= dx;  // the reference lies dx ahead in +x
  const ControlOutput out = c.run(s);
  // Eq. (23)-(25): theta~ = kp_x dx / g, phi~ = 0; Eq. (20): dw_theta = kp_theta theta~.
  const double theta_corr = c.gains.kp_x * dx / c.vehicle.gravity;
  CHECK(out.attitude_des.pitch == Approx(theta_corr).epsilon(4 * kEps));
  CHECK(out.attitude_des.roll == 0.0);
  const Eigen::Vector4d& w = out.command.rotor_speeds;
  CHECK(w[2] > w[0]);
  CHECK(w[2] - c.hover.rotor_speeds[2] == Approx(c.gains.kp_theta * theta_corr).epsilon(1e-12));
  CHECK(w[1] == c.hover.rotor_speeds[1]);
  CHECK(w[3] == c.hover.rotor_speeds[3]);
}

TEST_CASE("a position error in +y at yaw 0 commands a negative roll correction (w4 > w2)",
          "[controller]") {
  const Case c(euler_deg(0, 0, 0));
  State s = c.at_reference();
  const double dy = 0.1;
  s.p_WB.y() -= dy;  // the reference lies dy ahead in +y
  const ControlOutput out = c.run(s);
  // R_WB e_z = (.., -sin(phi), ..) at small phi: moving to +y needs phi < 0.
  const double phi_corr = -c.gains.kp_y * dy / c.vehicle.gravity;
  CHECK(out.attitude_des.roll == Approx(phi_corr).epsilon(4 * kEps));
  CHECK(out.attitude_des.pitch == 0.0);
  const Eigen::Vector4d& w = out.command.rotor_speeds;
  CHECK(w[3] > w[1]);
  CHECK(w[0] == c.hover.rotor_speeds[0]);
  CHECK(w[2] == c.hover.rotor_speeds[2]);
}

TEST_CASE("at yaw 90 deg a position error in +x commands a positive roll correction",
          "[controller]") {
  // Body x points along world y, body y along world -x: rolling positive tilts the thrust
  // towards -y_B = +x_W. Eq. (24) as corrected: phi~ = (s_psi a_x - c_psi a_y) / (g c_theta_h).
  const Case c(euler_deg(0, 0, 90));
  State s = c.at_reference();
  s.p_WB.x() -= 0.1;
  const ControlOutput out = c.run(s);
  CHECK(out.attitude_des.roll == Approx(c.gains.kp_x * 0.1 / c.vehicle.gravity).epsilon(1e-14));
  CHECK(std::abs(out.attitude_des.pitch) <= 1e-16);  // cos(pi/2) = 6e-17 times a small value
}

TEST_CASE("at a tilted hover the roll correction is scaled by 1 / cos(theta_h)", "[controller]") {
  const double theta_h = deg_to_rad(18.0);
  const Case c({0, theta_h, 0});
  State s = c.at_reference();
  s.p_WB.y() -= 0.1;
  const ControlOutput out = c.run(s);
  CHECK(out.attitude_des.roll ==
        Approx(-c.gains.kp_y * 0.1 / (c.vehicle.gravity * std::cos(theta_h))).epsilon(1e-14));
  CHECK(out.attitude_des.pitch == theta_h);
}

TEST_CASE("an altitude error raises all four speeds by m kp_z dz / (8 Kf w_h)", "[controller]") {
  // Vertical row of Eq. (8) linearised at level hover: m dz_ddot = 8 Kf w_h dw_f.
  const Case c(euler_deg(0, 0, 0));
  State s = c.at_reference();
  const double dz = 0.2;
  s.p_WB.z() -= dz;
  const ControlOutput out = c.run(s);
  const double w_h = c.hover.rotor_speeds[0];
  const double dw_f =
      c.vehicle.mass * c.gains.kp_z * dz / (8.0 * c.vehicle.thrust_coefficient * w_h);
  for (int i = 0; i < 4; ++i) {
    CHECK(out.command.rotor_speeds[i] - w_h == Approx(dw_f).epsilon(1e-12));
  }
  CHECK(out.command.tilts == Eigen::Vector4d::Zero());
}

TEST_CASE("a yaw error raises w1 and w3 and lowers w2 and w4", "[controller]") {
  const Case c(euler_deg(0, 0, 0));
  // The vehicle has yawed -5 deg: positive yaw torque wanted.
  const State s = state_at_rest(c.reference.p, euler_deg(0, 0, -5));
  const ControlOutput out = c.run(s);
  const double dw_psi = c.gains.kp_psi * deg_to_rad(5.0);
  const Eigen::Vector4d expected =
      c.hover.rotor_speeds + Eigen::Vector4d(dw_psi, -dw_psi, dw_psi, -dw_psi);
  // Euler round trip of the -5 deg attitude: 1e-15 rad times kp_psi.
  CHECK(max_abs_diff(out.command.rotor_speeds, expected) <= kSpeedTol);
}

TEST_CASE("the yaw error is taken the short way round across +-180 deg", "[controller]") {
  // Reference 179 deg, vehicle at -179 deg: the error is -2 deg, not +358 deg.
  const Case c(euler_deg(0, 0, 179));
  const State s = state_at_rest(c.reference.p, euler_deg(0, 0, -179));
  const ControlOutput out = c.run(s);
  const double dw_psi = -c.gains.kp_psi * deg_to_rad(2.0);
  CHECK(out.command.rotor_speeds[0] - c.hover.rotor_speeds[0] == Approx(dw_psi).epsilon(1e-9));
}

TEST_CASE("body rates are damped: a roll rate p lowers w2, raises w4 and backs off the tilt",
          "[controller]") {
  const Case c(euler_deg(0, 0, 0));
  State s = c.at_reference();
  s.w_WB_B.x() = 0.5;
  const ControlOutput out = c.run(s);
  const double dw_phi = -c.gains.kd_phi * 0.5;
  CHECK(out.command.rotor_speeds[1] - c.hover.rotor_speeds[1] == Approx(dw_phi).epsilon(1e-12));
  CHECK(out.command.rotor_speeds[3] - c.hover.rotor_speeds[3] == Approx(-dw_phi).epsilon(1e-12));
  // Eq. (22): d_phi_h = -kd_phi_h p, applied to the parallel pair 1-3.
  CHECK(out.command.tilts == pair_tilts(-c.gains.kd_phi_h * 0.5, 0.0));
}

TEST_CASE("a hover-attitude ramp feeds its rate forward as the body-rate reference",
          "[controller]") {
  Case c(euler_deg(0, 10, 0));
  c.reference.attitude_rate.pitch = 0.1;  // [rad/s] theta_h ramping
  const ControlOutput out = c.run(c.at_reference());
  // At roll 0, Eq. (M4) gives q_des = theta_dot: dw_theta = kd_theta 0.1 (w3 up, w1 down).
  const double dw_theta = c.gains.kd_theta * 0.1;
  CHECK(out.command.rotor_speeds[2] - c.hover.rotor_speeds[2] ==
        Approx(dw_theta).margin(kSpeedTol));
  CHECK(out.command.rotor_speeds[0] - c.hover.rotor_speeds[0] ==
        Approx(-dw_theta).margin(kSpeedTol));
}

TEST_CASE("the attitude correction is bounded by max_attitude_correction", "[controller]") {
  const Case c(euler_deg(0, 0, 0));
  State s = c.at_reference();
  s.p_WB -= Eigen::Vector3d(50.0, -50.0, 0.0);  // kp dx / g = 30 rad: far beyond the bound
  const ControlOutput out = c.run(s);
  CHECK(out.attitude_des.pitch == c.gains.max_attitude_correction);
  CHECK(out.attitude_des.roll == c.gains.max_attitude_correction);
}

TEST_CASE("tilt commands keep each pair parallel", "[controller]") {
  const Case c(euler_deg(5, -8, 20));
  State s = state_at_rest({0.5, -0.3, 0.7}, euler_deg(-3, 4, 10));
  s.w_WB_B = {0.2, -0.1, 0.3};
  const ControlOutput out = c.run(s);
  CHECK(out.command.tilts[2] == -out.command.tilts[0]);
  CHECK(out.command.tilts[3] == -out.command.tilts[1]);
}
