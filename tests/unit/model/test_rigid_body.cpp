// Rigid-body derivative: equilibria (level hover, Theorems 1-2), the reaction-torque imbalance of
// the tilted hover, free fall, the gyroscopic term, drag, the quaternion kinematics, and the
// reduction to the plain quadrotor of Eq. (2) and (4) at zero tilt.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/rigid_body.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::kEps;
using tiltsim::test::level_hover_speed;
using tiltsim::test::max_abs_diff;
using tiltsim::test::reference_vehicle;
using tiltsim::test::state_at_rest;
using tiltsim::test::str;
using tiltsim::test::vehicle_without_reaction_torque;

namespace {

// Scales for "zero to rounding": the derivative is a difference of terms of size g (linear) and
// l Kf w^2 / I (angular), each formed from a handful of products; 1e-12 of the scale is ~5000
// ulp, far above the rounding (~10 ulp) and far below any physical imbalance (the smallest one
// tested below, Km's, is ~0.2 of the angular scale).
constexpr double kBalanceRel = 1e-12;

double angular_scale(const Vehicle& v, double w) {
  return v.arm_length * v.thrust_coefficient * w * w / v.inertia.minCoeff();
}

ActuatorValues equal_speeds(double w, const Eigen::Vector4d& tilts) {
  ActuatorValues a;
  a.rotor_speeds.setConstant(w);
  a.tilts = tilts;
  return a;
}

// Theorems 1-2 / Eq. (14): equal speeds sqrt(m g / (4 Kf cos(attitude))) with the pair tilted by
// twice the attitude angle, written out here from the paper (not through theorem_hover()).
double eq14_speed(const Vehicle& v, double angle) {
  return std::sqrt(v.mass * v.gravity / (4.0 * v.thrust_coefficient * std::cos(angle)));
}

void require_balanced(const Vehicle& v, const State& s, const ActuatorValues& u) {
  const StateDot d = rigid_body_derivative(v, s, u);
  const double w = u.rotor_speeds.maxCoeff();
  INFO("v_dot " << str(d.v_dot) << "  w_dot " << str(d.w_dot));
  CHECK(d.p_dot == s.v_WB);
  CHECK(d.v_dot.norm() <= kBalanceRel * v.gravity);
  CHECK(d.w_dot.norm() <= kBalanceRel * angular_scale(v, w));
  CHECK(d.q_dot == Eigen::Vector4d::Zero());  // w = 0 exactly
}

}  // namespace

TEST_CASE("level hover at Eq. (7)'s w_h has zero derivative", "[dynamics]") {
  const Vehicle v = reference_vehicle();
  const double w_h = level_hover_speed(v);
  // Any yaw: the hover does not depend on heading.
  for (double yaw : {0.0, 45.0, -120.0}) {
    require_balanced(v, state_at_rest({0.1, -2, 1}, euler_deg(0, 0, yaw)),
                     equal_speeds(w_h, Eigen::Vector4d::Zero()));
  }
}

TEST_CASE(
    "Theorem 1 (Km = 0): roll phi with theta_1 = -theta_3 = 2 phi at Eq. (14) speed is an "
    "equilibrium",
    "[dynamics][theorem]") {
  const Vehicle v = vehicle_without_reaction_torque();
  for (double phi_deg : {-25.0, -10.0, 5.0, 10.0, 18.0, 30.0}) {
    const double phi = deg_to_rad(phi_deg);
    INFO("roll " << phi_deg << " deg");
    require_balanced(v, state_at_rest({0, 0, 1}, {phi, 0, 0}),
                     equal_speeds(eq14_speed(v, phi), pair_tilts(2 * phi, 0)));
  }
}

TEST_CASE(
    "Theorem 2 (Km = 0): pitch theta with theta_2 = -theta_4 = 2 theta at Eq. (14) speed is "
    "an equilibrium",
    "[dynamics][theorem]") {
  const Vehicle v = vehicle_without_reaction_torque();
  for (double theta_deg : {-25.0, -10.0, 5.0, 10.0, 18.0, 30.0}) {
    const double theta = deg_to_rad(theta_deg);
    INFO("pitch " << theta_deg << " deg");
    require_balanced(v, state_at_rest({0, 0, 1}, {0, theta, 0}),
                     equal_speeds(eq14_speed(v, theta), pair_tilts(0, 2 * theta)));
  }
}

TEST_CASE("Theorem 1-2 equilibria hold at any yaw (Km = 0)", "[dynamics][theorem]") {
  const Vehicle v = vehicle_without_reaction_torque();
  const double a = deg_to_rad(18.0);
  for (double yaw : {-150.0, 30.0, 90.0}) {
    INFO("yaw " << yaw << " deg");
    require_balanced(v, state_at_rest({0, 0, 1}, {a, 0, deg_to_rad(yaw)}),
                     equal_speeds(eq14_speed(v, a), pair_tilts(2 * a, 0)));
    require_balanced(v, state_at_rest({0, 0, 1}, {0, a, deg_to_rad(yaw)}),
                     equal_speeds(eq14_speed(v, a), pair_tilts(0, 2 * a)));
  }
}

TEST_CASE(
    "with Km > 0 the tilted equal-speed hover is not balanced: the reaction torques of a "
    "tilted pair do not cancel",
    "[dynamics][theorem]") {
  // Force is still balanced (Km only makes torque), but the pair's reaction torques
  // sigma_1 Km w^2 a_1 + sigma_3 Km w^2 a_3 = 2 Km w^2 a_1 no longer oppose those of the untilted
  // pair (-2 Km w^2 e_z). Roll phi: tau = Km w^2 (0, 2 sin 2phi, 2 cos 2phi - 2);
  // pitch theta: tau = Km w^2 (2 sin 2theta, 0, 2 - 2 cos 2theta).
  const Vehicle v = reference_vehicle();
  const double a = deg_to_rad(18.0);
  const double w = eq14_speed(v, a);
  const double M = v.torque_coefficient * w * w;
  const Eigen::Vector3d& J = v.inertia;

  SECTION("roll") {
    const StateDot d = rigid_body_derivative(v, state_at_rest({0, 0, 1}, {a, 0, 0}),
                                             equal_speeds(w, pair_tilts(2 * a, 0)));
    const Eigen::Vector3d tau(0, 2 * M * std::sin(2 * a), 2 * M * std::cos(2 * a) - 2 * M);
    CHECK(d.v_dot.norm() <= kBalanceRel * v.gravity);
    CHECK(max_abs_diff(d.w_dot, tau.cwiseQuotient(J)) <= 1e-12 * tau.norm() / J.minCoeff());
    CHECK(d.w_dot.norm() > 1.0);  // rad/s^2: ~11 rad/s^2 about y, not rounding
  }
  SECTION("pitch") {
    const StateDot d = rigid_body_derivative(v, state_at_rest({0, 0, 1}, {0, a, 0}),
                                             equal_speeds(w, pair_tilts(0, 2 * a)));
    const Eigen::Vector3d tau(2 * M * std::sin(2 * a), 0, 2 * M - 2 * M * std::cos(2 * a));
    CHECK(d.v_dot.norm() <= kBalanceRel * v.gravity);
    CHECK(max_abs_diff(d.w_dot, tau.cwiseQuotient(J)) <= 1e-12 * tau.norm() / J.minCoeff());
    CHECK(d.w_dot.norm() > 1.0);
  }
}

TEST_CASE("theorem_hover's operating point is an equilibrium when Km = 0", "[dynamics][theorem]") {
  const Vehicle v = vehicle_without_reaction_torque();
  for (const EulerAngles& e : {euler_deg(10, 0, 0), euler_deg(0, -18, 45), euler_deg(0, 0, 0)}) {
    require_balanced(v, state_at_rest({0, 0, 1}, e), theorem_hover(v, e));
  }
}

TEST_CASE("with the rotors stopped the body falls at -g, whatever its attitude", "[dynamics]") {
  const Vehicle v = reference_vehicle();
  State s = state_at_rest({1, 2, 3}, euler_deg(30, -20, 100));
  s.v_WB = {0.5, -1.0, 2.0};
  const StateDot d = rigid_body_derivative(v, s, ActuatorValues{});
  CHECK(d.p_dot == s.v_WB);
  // (m g) / m is g to one rounding of the product and one of the quotient.
  CHECK(max_abs_diff(d.v_dot, Eigen::Vector3d(0, 0, -v.gravity)) <= 2 * kEps * v.gravity);
  CHECK(d.w_dot == Eigen::Vector3d::Zero());
}

TEST_CASE("the gyroscopic term -w x (J w) drives an asymmetric body", "[dynamics]") {
  // J = diag(1, 2, 3), w = (1, 1, 1): w x J w = (1, -2, 1), so w_dot = -(1, -2, 1) ./ J
  // = (-1, 1, -1/3). All values are small integers: exact.
  Vehicle v = reference_vehicle();
  v.inertia = {1.0, 2.0, 3.0};
  State s;
  s.w_WB_B = {1.0, 1.0, 1.0};
  const StateDot d = rigid_body_derivative(v, s, ActuatorValues{});
  CHECK(d.w_dot == Eigen::Vector3d(-1.0, 1.0, -1.0 / 3.0));
  // A symmetric body spinning about any axis feels no gyroscopic torque.
  v.inertia = {2.0, 2.0, 2.0};
  CHECK(rigid_body_derivative(v, s, ActuatorValues{}).w_dot == Eigen::Vector3d::Zero());
}

TEST_CASE("quaternion derivative is 1/2 q (x) (0, w)", "[dynamics]") {
  const Vehicle v = reference_vehicle();
  State s;
  s.w_WB_B = {0.2, -0.4, 0.6};
  // At q = identity: q_dot = (w / 2, 0) in (x, y, z, w) order, exactly.
  CHECK(rigid_body_derivative(v, s, ActuatorValues{}).q_dot == Eigen::Vector4d(0.1, -0.2, 0.3, 0));
  // Elsewhere the derivative is tangent to the unit sphere: q . q_dot = 0 to rounding.
  s.q_WB = tiltsim::quaternion_from_euler(euler_deg(40, 10, -70));
  const Eigen::Vector4d q_dot = rigid_body_derivative(v, s, ActuatorValues{}).q_dot;
  CHECK(std::abs(s.q_WB.coeffs().dot(q_dot)) <= 8 * kEps);
  CHECK(q_dot.norm() == Approx(0.5 * s.w_WB_B.norm()).epsilon(8 * kEps));
}

TEST_CASE("drag opposes velocity in W and body rates in B", "[dynamics]") {
  Vehicle v = reference_vehicle();
  v.linear_drag = {0.1, 0.2, 0.3};
  v.angular_drag = {0.01, 0.02, 0.03};
  v.inertia = {0.5, 0.5, 0.5};  // symmetric: no gyroscopic torque
  State s = state_at_rest({0, 0, 0}, euler_deg(0, 0, 30));
  s.v_WB = {1.0, -2.0, 3.0};
  s.w_WB_B = {1.0, 1.0, -1.0};
  const StateDot d = rigid_body_derivative(v, s, ActuatorValues{});
  const Eigen::Vector3d v_dot(-0.1 / v.mass, 0.4 / v.mass, -0.9 / v.mass - v.gravity);
  CHECK(max_abs_diff(d.v_dot, v_dot) <= 8 * kEps * v.gravity);
  CHECK(max_abs_diff(d.w_dot, Eigen::Vector3d(-0.02, -0.04, 0.06)) <= 8 * kEps);
}

TEST_CASE("at zero tilt the model is the plain quadrotor of Eq. (2) and (4)", "[dynamics]") {
  // Eq. (2): m x_ddot = sum F (s_psi s_phi + c_psi s_theta c_phi), and so on; Eq. (4) in the
  // pinned layout (rotors 1, 3 on x; docs/model.md erratum on Eq. (4)): roll torque l (F2 - F4),
  // pitch l (F3 - F1), yaw Km (w1^2 - w2^2 + w3^2 - w4^2). No drag, no body rate.
  const Vehicle v = reference_vehicle();
  const EulerAngles e = euler_deg(12, -7, 40);
  const State s = state_at_rest({0, 0, 0}, e);
  ActuatorValues u;
  u.rotor_speeds = {610, 640, 600, 630};
  const StateDot d = rigid_body_derivative(v, s, u);

  const Eigen::Vector4d F = v.thrust_coefficient * u.rotor_speeds.cwiseAbs2();
  const Eigen::Vector4d M = v.torque_coefficient * u.rotor_speeds.cwiseAbs2();
  const double sum_F = F.sum();
  const double sf = std::sin(e.roll), cf = std::cos(e.roll), st = std::sin(e.pitch),
               ct = std::cos(e.pitch), sp = std::sin(e.yaw), cp = std::cos(e.yaw);
  const Eigen::Vector3d accel(sum_F * (sp * sf + cp * st * cf) / v.mass,
                              sum_F * (sp * st * cf - cp * sf) / v.mass,
                              sum_F * (ct * cf) / v.mass - v.gravity);
  const double l = v.arm_length;
  const Eigen::Vector3d w_dot(l * (F[1] - F[3]) / v.inertia.x(), l * (F[2] - F[0]) / v.inertia.y(),
                              (M[0] - M[1] + M[2] - M[3]) / v.inertia.z());
  // Quaternion vs Eq. (1) matrix: ~1e-15 relative; the torque differences cancel ~1/10 of F.
  CHECK(max_abs_diff(d.v_dot, accel) <= 1e-13 * v.gravity);
  CHECK(max_abs_diff(d.w_dot, w_dot) <= 1e-12 * w_dot.norm());
}
