// The paper's Eq. (8)-(9) form (paper_dynamics.hpp) against the rigid body and against the plain
// quadrotor of Eq. (2) and (4).
#include <catch2/catch.hpp>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/paper_dynamics.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/sim/integrators.hpp"

using namespace tiltsim;
using tiltsim::testing::open_loop_scenario;
using tiltsim::testing::reference_vehicle;
using tiltsim::testing::run;

namespace {

// A spread of attitudes, speeds and tilts (angles in rad, speeds in rad/s), away from pitch 90.
struct Case {
  EulerAngles attitude;
  Eigen::Vector4d speeds;
  Eigen::Vector4d tilts;
};
const Case kCases[] = {
    {{0.0, 0.0, 0.0}, {620, 620, 620, 620}, {0, 0, 0, 0}},
    {{0.3, -0.2, 1.1}, {600, 640, 610, 590}, {0.4, -0.3, -0.4, 0.3}},
    {{-1.2, 0.9, -2.8}, {700, 500, 650, 550}, {-0.7, 0.2, 0.5, -0.9}},
    {{2.5, -1.3, 0.4}, {300, 900, 450, 800}, {1.1, 0.6, -0.2, 0.05}},
};

// Angle of the rotation taking q1 to q2 [rad].
double angle_between(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
  const Eigen::Quaterniond d = q1.conjugate() * q2;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace

TEST_CASE("Eq. (8) expanded equals R_WB f_B in the pinned convention", "[paper]") {
  const Vehicle v = reference_vehicle();
  for (const Case& c : kCases) {
    const Eigen::Vector4d F = v.thrust_coefficient * c.speeds.cwiseProduct(c.speeds);
    const Wrench w = rotor_wrench_B(v, c.speeds, c.tilts);
    const Eigen::Vector3d expected = rotation_from_euler(c.attitude) * w.f_B;
    // Same terms summed in another order: a few ulps of sum F ~ 5 N.
    CHECK((paper_rotor_force_W(c.attitude, F, c.tilts) - expected).norm() < 1e-13 * F.sum());
  }
}

TEST_CASE("Eq. (9)'s torques in the pinned layout equal tau_B of Eq. (M7)", "[paper]") {
  const Vehicle v = reference_vehicle();
  for (const Case& c : kCases) {
    const Eigen::Vector4d w2 = c.speeds.cwiseProduct(c.speeds);
    const Eigen::Vector3d tau = paper_rotor_torque_B(v.arm_length, v.thrust_coefficient * w2,
                                                     v.torque_coefficient * w2, c.tilts);
    const Wrench w = rotor_wrench_B(v, c.speeds, c.tilts);
    // Rounding of sums of terms up to l F ~ 0.5 N m.
    CHECK((tau - w.tau_B).norm() < 1e-14);
  }
}

TEST_CASE("Euler-rate map inverts E and E_dot is the derivative of E eta_dot", "[paper]") {
  const Eigen::Vector3d eta_dot(0.7, -1.3, 2.1), eta_ddot(-3.0, 1.5, 0.4);
  for (const Case& c : kCases) {
    const Eigen::Vector3d w = euler_rates_to_body_rates(c.attitude) * eta_dot;
    CHECK((euler_rates_from_body_rates(c.attitude, w) - eta_dot).norm() < 1e-13);
    // d/dt [E(eta(t)) eta_dot(t)] at t = 0 for eta(t) = eta0 + eta_dot t + eta_ddot t^2 / 2.
    auto w_at = [&](double t) {
      const EulerAngles e{c.attitude.roll + eta_dot.x() * t + 0.5 * eta_ddot.x() * t * t,
                          c.attitude.pitch + eta_dot.y() * t + 0.5 * eta_ddot.y() * t * t,
                          c.attitude.yaw + eta_dot.z() * t + 0.5 * eta_ddot.z() * t * t};
      return Eigen::Vector3d(euler_rates_to_body_rates(e) * (eta_dot + eta_ddot * t));
    };
    const double h = 1e-5;
    const Eigen::Vector3d numeric = (w_at(h) - w_at(-h)) / (2 * h);
    // Central difference: h^2 |w'''| / 6 ~ 1e-9, rounding eps |w| / h ~ 1e-10.
    CHECK((body_rate_derivative(c.attitude, eta_dot, eta_ddot) - numeric).norm() < 1e-8);
  }
}

TEST_CASE("with zero tilt the paper model is the plain quadrotor of Eq. (2) and (4), pinned layout",
          "[paper]") {
  Vehicle v = reference_vehicle();
  v.linear_drag = {0.1, 0.2, 0.3};
  v.angular_drag = {1e-3, 2e-3, 3e-3};
  const Eigen::Vector3d eta_dot(0.4, -0.6, 0.9);  // [rad/s]
  for (const Case& c : kCases) {
    State s;
    s.q_WB = quaternion_from_euler(c.attitude);
    s.w_WB_B = euler_rates_to_body_rates(c.attitude) * eta_dot;
    s.v_WB = {1.0, -2.0, 0.5};
    ActuatorValues u;
    u.rotor_speeds = c.speeds;
    const StateDot d = paper_derivative(v, s, u, Eigen::Vector3d::Zero());

    const Eigen::Vector4d F = v.thrust_coefficient * c.speeds.cwiseProduct(c.speeds);
    const Eigen::Vector4d M = v.torque_coefficient * c.speeds.cwiseProduct(c.speeds);
    const double sum_F = F.sum();
    const double cf = std::cos(c.attitude.roll), sf = std::sin(c.attitude.roll);
    const double ct = std::cos(c.attitude.pitch), st = std::sin(c.attitude.pitch);
    const double cp = std::cos(c.attitude.yaw), sp = std::sin(c.attitude.yaw);
    // Eq. (2) as printed.
    const Eigen::Vector3d eq2(
        sum_F * (sp * sf + cp * st * cf) - v.linear_drag.x() * s.v_WB.x(),
        sum_F * (sp * st * cf - cp * sf) - v.linear_drag.y() * s.v_WB.y(),
        sum_F * (ct * cf) - v.mass * v.gravity - v.linear_drag.z() * s.v_WB.z());
    CHECK((d.v_dot - eq2 / v.mass).norm() < 1e-13);
    // Eq. (4) with rotors 1, 3 on x and 2, 4 on y (the pinned layout; the printed Eq. (4) has them
    // the other way round): roll from rotors 2 and 4, pitch from 3 and 1, yaw as printed. The drag
    // is C' times the Euler rate (the printed l(... - C' phi_dot) puts l on it; tiltsim keeps C' in
    // N m s/rad for both models, docs/model.md).
    const Eigen::Vector3d eq4(v.arm_length * (F[1] - F[3]) - v.angular_drag.x() * eta_dot.x(),
                              v.arm_length * (F[2] - F[0]) - v.angular_drag.y() * eta_dot.y(),
                              M[0] - M[1] + M[2] - M[3] - v.angular_drag.z() * eta_dot.z());
    const Eigen::Vector3d eta_ddot = eq4.cwiseQuotient(v.inertia);
    // The model's w_dot mapped back to Euler accelerations: eta_ddot = E^-1 (w_dot - E_dot
    // eta_dot).
    const Eigen::Vector3d e_dot_eta_dot =
        body_rate_derivative(c.attitude, eta_dot, Eigen::Vector3d::Zero());
    const Eigen::Vector3d model_eta_ddot =
        euler_rates_from_body_rates(c.attitude, d.w_dot - e_dot_eta_dot);
    // eta_ddot ~ 30 rad/s^2 here; rounding through E and E^-1 (|tan pitch| <= 3.6): 1e-12.
    CHECK((model_eta_ddot - eta_ddot).norm() < 1e-11);
  }
}

TEST_CASE("paper and rigid-body models agree to first order near hover", "[paper]") {
  Vehicle v = reference_vehicle();
  v.angular_drag = {1e-3, 1e-3, 2e-3};
  const ActuatorValues hover = theorem_hover(v, EulerAngles{});
  // The difference of the two derivatives at hover + eps * delta, for all state and input
  // directions at once.
  auto difference = [&](double eps) {
    State s;
    s.q_WB = quaternion_from_euler({eps * 1.0, eps * -0.7, eps * 0.5});
    s.w_WB_B = eps * Eigen::Vector3d(2.0, 1.0, -1.5);
    s.v_WB = eps * Eigen::Vector3d(1.0, 1.0, 1.0);
    ActuatorValues u = hover;
    u.rotor_speeds += eps * Eigen::Vector4d(3000, -2000, 1000, 500);
    u.tilts = eps * Eigen::Vector4d(0.3, -0.2, 0.1, 0.4);
    const StateDot r = rigid_body_derivative(v, s, u);
    const StateDot p = paper_derivative(v, s, u, Eigen::Vector3d::Zero());
    CHECK((p.v_dot - r.v_dot).norm() < 1e-14);  // Eq. (F1) is R_WB f_B: rounding only
    CHECK((p.q_dot - r.q_dot).norm() == 0.0);   // same kinematics
    return (p.w_dot - r.w_dot).norm();
  };
  CHECK(difference(0.0) == 0.0);
  // Second order: halving eps quarters the difference (the O(eps^3) rest moves the ratio by
  // ~eps, i.e. by a few percent at eps = 1e-2).
  const double d1 = difference(1e-2), d2 = difference(5e-3), d3 = difference(2.5e-3);
  INFO("w_dot difference " << d1 << ", " << d2 << ", " << d3 << " rad/s^2");
  CHECK(d1 / d2 == Approx(4.0).epsilon(0.1));
  CHECK(d2 / d3 == Approx(4.0).epsilon(0.05));
  // ... while each model's own response to the perturbation is first order (~eps):
  State s;
  s.w_WB_B = 1e-2 * Eigen::Vector3d(2.0, 1.0, -1.5);
  ActuatorValues u = hover;
  u.rotor_speeds += 1e-2 * Eigen::Vector4d(3000, -2000, 1000, 500);
  CHECK(rigid_body_derivative(v, s, u).w_dot.norm() > 100 * d1);
}

namespace {
// Torque-free axisymmetric body (Ix = Iy), closed form: the rates (p, q) turn at
// Omega = (Iz - Ix) r0 / Ix and R(t) = R0 exp(t [u]x) exp(-Omega t [e_z]x), u = (p0, q0, Iz r0 /
// Ix).
Eigen::Quaterniond rigid_tumble_attitude(const Vehicle& v, const Eigen::Vector3d& w0, double t) {
  const double ix = v.inertia.x(), iz = v.inertia.z();
  const Eigen::Vector3d u(w0.x(), w0.y(), iz * w0.z() / ix);
  const double omega = (iz - ix) * w0.z() / ix;
  return Eigen::Quaterniond(Eigen::AngleAxisd(u.norm() * t, u.normalized())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(-omega * t, Eigen::Vector3d::UnitZ()));
}
}  // namespace

TEST_CASE("in a fast tumble the paper model departs from the rigid body, by the closed forms' gap",
          "[paper]") {
  // Level start, w0 = (3, 0, 20) rad/s, no rotor thrust. Rigid body: Euler's equations with
  // Ix = Iy make (p, q) precess at Omega = 16.25 rad/s. Paper model: Eq. (9) without w x (J w)
  // keeps the Euler rates: phi = 3 t, theta = 0, psi = 20 t.
  const Vehicle v = reference_vehicle();
  REQUIRE(v.inertia.x() == v.inertia.y());
  const Eigen::Vector3d w0(3.0, 0.0, 20.0);
  const double T = 0.5;
  ActuatorValues off;
  Scenario s = open_loop_scenario(v, off, 1e-4, T, Integrator::kRk4);
  s.initial.w_WB_B = w0;
  s.sim.model = DynamicsModel::kRigidBody;
  const State rigid = run(s).back().state;
  s.sim.model = DynamicsModel::kPaper;
  const State paper = run(s).back().state;

  const Eigen::Quaterniond rigid_exact = rigid_tumble_attitude(v, w0, T);
  const Eigen::Quaterniond paper_exact = quaternion_from_euler({3.0 * T, 0.0, 20.0 * T});
  // RK4 at dt = 1e-4 with rates ~20 rad/s: (20 dt)^4 * 20 T ~ 2e-9 rad.
  CHECK(angle_between(rigid.q_WB, rigid_exact) < 1e-7);
  CHECK(angle_between(paper.q_WB, paper_exact) < 1e-7);
  const double omega = (v.inertia.z() - v.inertia.x()) * w0.z() / v.inertia.x();
  const Eigen::Vector3d rigid_rates(w0.x() * std::cos(omega * T), w0.x() * std::sin(omega * T),
                                    w0.z());
  const Eigen::Vector3d paper_rates(3.0, 20.0 * std::sin(3.0 * T), 20.0 * std::cos(3.0 * T));
  CHECK((rigid.w_WB_B - rigid_rates).norm() < 1e-7);
  CHECK((paper.w_WB_B - paper_rates).norm() < 1e-7);

  // By how much they differ: the gap of the closed forms, reproduced by the simulations.
  const double gap = angle_between(rigid_exact, paper_exact);
  const double rates_gap = (rigid_rates - paper_rates).norm();
  INFO("after " << T << " s: attitudes " << rad_to_deg(gap) << " deg apart, body rates "
                << rates_gap << " rad/s apart");
  CHECK(angle_between(rigid.q_WB, paper.q_WB) == Approx(gap).margin(1e-6));
  CHECK((rigid.w_WB_B - paper.w_WB_B).norm() == Approx(rates_gap).margin(1e-6));
  CHECK(rad_to_deg(gap) > 10.0);  // a tumble is where the w x (J w) coupling matters
  CHECK(rates_gap > 5.0);
}

TEST_CASE("the paper model in State coordinates integrates the paper's (eta, eta_dot) ODE",
          "[paper]") {
  // Independent integration of the paper's own state (p, v, eta, eta_dot) with RK4, against the
  // paper model run through tiltsim's State (quaternion and body rates). Open loop, tilted
  // rotors, unequal speeds: the vehicle rolls, pitches and yaws. Both converge to the same
  // solution; at dt = 1e-4 each is within ~1e-10 of it.
  Vehicle v = reference_vehicle();
  v.angular_drag = {2e-3, 2e-3, 3e-3};
  v.linear_drag = {0.1, 0.1, 0.2};
  ActuatorValues u;
  u.rotor_speeds = {640.0, 610.0, 600.0, 630.0};
  u.tilts = {0.2, -0.1, -0.15, 0.25};
  const double dt = 1e-4, T = 1.0;
  Scenario s = open_loop_scenario(v, u, dt, T, Integrator::kRk4);
  s.sim.model = DynamicsModel::kPaper;
  s.initial.q_WB = quaternion_from_euler({0.1, -0.2, 0.3});
  s.initial.w_WB_B = euler_rates_to_body_rates({0.1, -0.2, 0.3}) * Eigen::Vector3d(0.5, 0.2, -0.4);
  const State via_state = run(s).back().state;

  using Vec12 = Eigen::Matrix<double, 12, 1>;  // p, v, eta, eta_dot
  const Eigen::Vector4d w2 = u.rotor_speeds.cwiseProduct(u.rotor_speeds);
  auto f = [&](const Vec12& x) {
    const EulerAngles e{x[6], x[7], x[8]};
    const Eigen::Vector3d vel = x.segment<3>(3), eta_dot = x.segment<3>(9);
    Vec12 d;
    d.segment<3>(0) = vel;
    d.segment<3>(3) =
        (paper_rotor_force_W(e, v.thrust_coefficient * w2, u.tilts) -
         v.linear_drag.cwiseProduct(vel) - Eigen::Vector3d(0, 0, v.mass * v.gravity)) /
        v.mass;
    d.segment<3>(6) = eta_dot;
    d.segment<3>(9) = (paper_rotor_torque_B(v.arm_length, v.thrust_coefficient * w2,
                                            v.torque_coefficient * w2, u.tilts) -
                       v.angular_drag.cwiseProduct(eta_dot))
                          .cwiseQuotient(v.inertia);
    return d;
  };
  Vec12 x = Vec12::Zero();
  x.segment<3>(6) = Eigen::Vector3d(0.1, -0.2, 0.3);
  x.segment<3>(9) = Eigen::Vector3d(0.5, 0.2, -0.4);
  for (long k = 0; k < std::lround(T / dt); ++k) {
    const Vec12 k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2),
                k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Quaterniond q_direct = quaternion_from_euler({x[6], x[7], x[8]});
  INFO("attitude gap " << angle_between(via_state.q_WB, q_direct) << " rad, position gap "
                       << (via_state.p_WB - x.segment<3>(0)).norm() << " m");
  CHECK(angle_between(via_state.q_WB, q_direct) < 1e-9);
  CHECK((via_state.p_WB - x.segment<3>(0)).norm() < 1e-9);
  const EulerAngles e{x[6], x[7], x[8]};
  CHECK((euler_rates_from_body_rates(e, via_state.w_WB_B) - x.segment<3>(9)).norm() < 1e-8);
  // The rotation is real: the attitude moved by more than 20 degrees.
  CHECK(rad_to_deg(angle_between(s.initial.q_WB, q_direct)) > 20.0);
}
