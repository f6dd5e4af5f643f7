// Gyroscopic and reaction torques of spinning, tilting rotors (rotor_gyro.hpp).
#include <catch2/catch.hpp>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/rotor_gyro.hpp"

using namespace tiltsim;
using tiltsim::testing::open_loop_scenario;
using tiltsim::testing::reference_vehicle;
using tiltsim::testing::run;

TEST_CASE("thrust axis tilt derivative matches a central difference of thrust_axis_B", "[gyro]") {
  const double h = 1e-6;
  for (int i = 0; i < kNumRotors; ++i) {
    for (double tilt : {-0.7, 0.0, 0.3, 1.2}) {
      const Eigen::Vector3d numeric =
          (thrust_axis_B(i, tilt + h) - thrust_axis_B(i, tilt - h)) / (2 * h);
      // Central difference error h^2/6 |a'''| <= 2e-13, plus rounding eps/h ~ 1e-10.
      CHECK((thrust_axis_tilt_derivative_B(i, tilt) - numeric).norm() < 1e-9);
    }
  }
}

TEST_CASE("rotor angular momentum points against each rotor's reaction torque", "[gyro]") {
  // Rotor 1 at zero tilt makes the body reaction +Km w^2 e_z (sigma_1 = +1), so it spins about -z:
  // h_1 = -Jr w e_z. Rotor 2 (sigma_2 = -1) spins about +z.
  ActuatorValues a;
  a.rotor_speeds = {500.0, 0.0, 0.0, 0.0};
  CHECK(rotor_angular_momentum_B(2e-5, a).isApprox(Eigen::Vector3d(0, 0, -2e-5 * 500.0)));
  a.rotor_speeds = {0.0, 500.0, 0.0, 0.0};
  CHECK(rotor_angular_momentum_B(2e-5, a).isApprox(Eigen::Vector3d(0, 0, 2e-5 * 500.0)));
  // Equal speeds, no tilt: the pairs cancel.
  a.rotor_speeds.setConstant(600.0);
  CHECK(rotor_angular_momentum_B(2e-5, a).norm() == 0.0);
}

TEST_CASE("spin-up reaction pushes the body the way the steady reaction torque does", "[gyro]") {
  // The motor torque on a rotor spinning up is Jr w_dot + Km w^2 along its spin; the body feels
  // minus that along the spin axis, i.e. +sigma_i: both terms have the sign of sigma_i Km w^2 a_i.
  ActuatorValues a;
  a.rotor_speeds = {400.0, 400.0, 400.0, 400.0};
  for (int i = 0; i < kNumRotors; ++i) {
    ActuatorRates rates;
    rates.rotor_accelerations[i] = 1000.0;  // rad/s^2, rotor i spinning up
    const Eigen::Vector3d tau = rotor_gyroscopic_torque_B(3e-5, a, rates, Eigen::Vector3d::Zero());
    const double sigma = kSpinDirection[static_cast<std::size_t>(i)];
    CHECK(tau.isApprox(Eigen::Vector3d(0, 0, sigma * 3e-5 * 1000.0)));
  }
}

TEST_CASE("body rate across a spinning rotor gives the gyroscopic torque -w x h", "[gyro]") {
  ActuatorValues a;
  a.rotor_speeds = {700.0, 0.0, 0.0, 0.0};  // h = -Jr 700 e_z
  const double jr = 3e-5;
  const Eigen::Vector3d w(2.0, 0.0, 0.0);
  const Eigen::Vector3d tau = rotor_gyroscopic_torque_B(jr, a, ActuatorRates{}, w);
  // -(w x h) = -(2 e_x x (-jr 700 e_z)) = -(2 jr 700 e_y) ... e_x x e_z = -e_y.
  const Eigen::Vector3d expected = -w.cross(Eigen::Vector3d(0, 0, -jr * 700.0));
  CHECK(tau.isApprox(expected));
  CHECK(tau.y() == Approx(-2.0 * jr * 700.0));
}

TEST_CASE("tilting a spinning rotor gives -Jr w theta_dot da/dtheta, signed by its spin",
          "[gyro]") {
  ActuatorValues a;
  a.rotor_speeds = {800.0, 0.0, 0.0, 0.0};
  ActuatorRates rates;
  rates.tilt_rates[0] = 1.5;  // rad/s
  const double jr = 3e-5;
  const Eigen::Vector3d tau = rotor_gyroscopic_torque_B(jr, a, rates, Eigen::Vector3d::Zero());
  // h_dot_1 = -jr 800 * 1.5 * (0, 1, 0) at zero tilt; torque = -h_dot_1 = +jr 1200 e_y.
  CHECK(tau.isApprox(Eigen::Vector3d(0, jr * 1200.0, 0)));
}

namespace {
// Angular momentum of body and rotors in W: R_WB (J w + sum h_i).
Eigen::Vector3d total_momentum_W(const Vehicle& v, const State& s) {
  return s.q_WB.toRotationMatrix() *
         (v.inertia.cwiseProduct(s.w_WB_B) +
          rotor_angular_momentum_B(v.actuators.rotor_inertia, s.actuators));
}
}  // namespace

TEST_CASE("body and rotors keep their total angular momentum while rotors spin up and tilt",
          "[gyro]") {
  // No external torque: thrust and drag torque off (Kf = Km = 0), no body drag. Then every
  // rotor torque on the body is the reaction of a change of rotor momentum, Eq. (F16), and
  // R_WB (J w + sum h) is constant. Rotors spin up through a lag and tilt through a lagging,
  // slew-limited servo, while the body tumbles.
  Vehicle v = reference_vehicle();
  v.thrust_coefficient = 0.0;
  v.torque_coefficient = 0.0;
  v.actuators.rotor_inertia = 6e-5;
  v.actuators.motor_time_constant = 0.02;
  v.actuators.servo_time_constant = 0.03;
  v.actuators.max_tilt_rate = deg_to_rad(300.0);
  ActuatorValues command;
  command.rotor_speeds = {500.0, 300.0, 400.0, 650.0};
  command.tilts = {deg_to_rad(20.0), deg_to_rad(-10.0), deg_to_rad(5.0), deg_to_rad(30.0)};
  for (DynamicsModel model : {DynamicsModel::kRigidBody}) {
    Scenario s = open_loop_scenario(v, command, 1e-4, 0.5, Integrator::kRk4);
    s.sim.model = model;
    s.initial.w_WB_B = {0.3, -0.2, 0.5};
    const auto samples = run(s);
    const Eigen::Vector3d H0 = total_momentum_W(v, samples.front().state);
    double drift = 0.0;
    for (const auto& r : samples)
      drift = std::max(drift, (total_momentum_W(v, r.state) - H0).norm());
    const double scale = total_momentum_W(v, samples.back().state).norm();
    INFO("max |H - H0| = " << drift << " of |H| = " << scale);
    // RK4 at dt = tau_m / 200: the lag's local error (dt/tau)^5/120 ~ 3e-14 per step; the
    // quaternion renormalisation and rounding add ~1e-15 per step over 5000 steps. 1e-9
    // relative leaves margin; an error in any term of Eq. (F15)-(F16) gives ~1e-2 relative.
    CHECK(drift < 1e-9 * scale);
    // The rotors' momentum really changed (the test is not vacuous).
    CHECK(
        rotor_angular_momentum_B(v.actuators.rotor_inertia, samples.back().state.actuators).norm() >
        0.1 * scale);
  }
}
