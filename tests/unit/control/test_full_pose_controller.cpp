// The full-pose controller's pure functions (full_pose_controller.hpp, docs/control.md §2).
#include <catch2/catch.hpp>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/control/full_pose_controller.hpp"
#include "tiltsim/model/allocation.hpp"

using namespace tiltsim;

namespace {

Vehicle test_vehicle() { return testing::reference_vehicle(); }  // configs/vehicle.yaml

FullPoseGains test_gains() {
  FullPoseGains g;
  g.kp_position = {16, 16, 16};
  g.kd_position = {8, 8, 8};
  g.kp_attitude = {1600, 1600, 1600};
  g.kd_attitude = {80, 80, 80};
  return g;
}

}  // namespace

TEST_CASE("the position loop on its reference gives the weight plus m times the feedforward",
          "[full_pose]") {
  const Vehicle v = test_vehicle();
  ReferenceSample r;
  r.p = {1, 2, 3};
  r.v = {0.5, 0, 0};
  r.a = {0.25, -0.5, 1.0};
  State x;
  x.p_WB = r.p;
  x.v_WB = r.v;
  const Eigen::Vector3d f = position_force_W(v, test_gains(), r, x);  // (C10)
  CHECK(f.x() == v.mass * 0.25);
  CHECK(f.y() == v.mass * -0.5);
  CHECK(f.z() == v.mass * (1.0 + v.gravity));
  // An error of 1 cm in x and 1 cm/s in y: kp and kd times the mass.
  x.p_WB.x() -= 0.01;
  x.v_WB.y() -= 0.01;
  const Eigen::Vector3d g = position_force_W(v, test_gains(), r, x);
  CHECK(g.x() == Approx(v.mass * (0.25 + 16 * 0.01)).epsilon(1e-14));
  CHECK(g.y() == Approx(v.mass * (-0.5 + 8 * 0.01)).epsilon(1e-14));
}

TEST_CASE("the attitude errors of Lee et al. are zero on the target and angle x axis near it",
          "[full_pose]") {
  const EulerAngles e{deg_to_rad(30), deg_to_rad(30), deg_to_rad(10)};
  const AttitudeTarget target = attitude_target(e, {});
  CHECK(target.w_WD_D.isZero(0.0));
  CHECK(target.dw_WD_D.isZero(0.0));
  const AttitudeError zero = attitude_error(target, target.R_WD, Eigen::Vector3d::Zero());
  CHECK(zero.e_R.norm() < 1e-15);
  CHECK(zero.e_w.isZero(0.0));
  // R = R_D exp(alpha n^): e_R = sin(alpha) n (Lee et al., Eq. (10)).
  const double alpha = 0.01;
  const Eigen::Vector3d n = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Matrix3d R = target.R_WD * Eigen::AngleAxisd(alpha, n).toRotationMatrix();
  const AttitudeError small = attitude_error(target, R, Eigen::Vector3d::Zero());
  CHECK((small.e_R - std::sin(alpha) * n).norm() < 1e-15);
}

TEST_CASE("the rate feedforward is the Euler-rate map and its derivative along a segment",
          "[full_pose]") {
  // A linear segment of the schedule: e(t) = e0 + t e_dot. (C12) against central differences.
  const EulerAngles e0{0.3, -0.4, 0.2};
  const EulerAngles rate{0.5, -0.7, 0.9};  // [rad/s]
  const auto at = [&](double t) {
    return EulerAngles{e0.roll + t * rate.roll, e0.pitch + t * rate.pitch, e0.yaw + t * rate.yaw};
  };
  const AttitudeTarget target = attitude_target(e0, rate);
  const Eigen::Vector3d e_dot(rate.roll, rate.pitch, rate.yaw);
  CHECK((target.w_WD_D - euler_rates_to_body_rates(e0) * e_dot).norm() < 1e-15);
  const double h = 1e-5;
  const Eigen::Vector3d difference =
      (attitude_target(at(h), rate).w_WD_D - attitude_target(at(-h), rate).w_WD_D) / (2 * h);
  // Central difference error O(h^2 |w'''|) ~ 1e-10, rounding ~ 1e-16 / h ~ 1e-11.
  CHECK((target.dw_WD_D - difference).norm() < 1e-9);
  // And the body rate of R_WD(t) itself: R^T dR/dt = w^ (a second, independent reference).
  const Eigen::Matrix3d dR =
      (attitude_target(at(h), rate).R_WD - attitude_target(at(-h), rate).R_WD) / (2 * h);
  const Eigen::Matrix3d W = target.R_WD.transpose() * dR;
  CHECK((Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)) - target.w_WD_D).norm() < 1e-9);
}

TEST_CASE("the torque on the target is the gyroscopic and feedforward term alone", "[full_pose]") {
  const Vehicle v = test_vehicle();
  const EulerAngles e{0.1, 0.2, 0.3};
  const EulerAngles rate{0.2, -0.1, 0.05};
  const AttitudeTarget target = attitude_target(e, rate);
  // On the target, with the body turning at w_d: e_R = e_w = 0, so tau = w x J w + J dw_d
  // (w^ w_d = 0): exactly the torque the rigid body (M9) needs to follow R_D.
  const Eigen::Vector3d w = target.w_WD_D;
  const Eigen::Vector3d tau = attitude_torque_B(v, test_gains(), target, target.R_WD, w);
  const Eigen::Vector3d J = v.inertia;
  const Eigen::Vector3d expected = w.cross(J.cwiseProduct(w)) + J.cwiseProduct(target.dw_WD_D);
  CHECK((tau - expected).norm() < 1e-15);
  // A rate error alone: -J kd e_w on top.
  const Eigen::Vector3d dw(0.01, 0, 0);
  const Eigen::Vector3d tau2 = attitude_torque_B(v, test_gains(), target, target.R_WD, w + dw);
  const Eigen::Vector3d w2 = w + dw;
  const Eigen::Vector3d expected2 = -J.cwiseProduct(Eigen::Vector3d(80, 80, 80).cwiseProduct(dw)) +
                                    w2.cross(J.cwiseProduct(w2)) -
                                    J.cwiseProduct(w2.cross(w) - target.dw_WD_D);
  CHECK((tau2 - expected2).norm() < 1e-15);
}

TEST_CASE("the controller at rest on its target commands the exact rest wrench", "[full_pose]") {
  const Vehicle v = test_vehicle();
  const WrenchAllocator allocator(v);
  const EulerAngles e{deg_to_rad(30), deg_to_rad(30), 0};
  ReferenceSample r;
  r.p = {0, 0, 1};
  r.attitude = e;
  State x;
  x.p_WB = r.p;
  x.q_WB = quaternion_from_euler(e);
  const FullPoseOutput out = full_pose_controller(v, test_gains(), allocator, r,
                                                  attitude_target(e, {}), RotorVector::Zero(), x);
  CHECK_FALSE(out.saturated);
  const Wrench w = rotor_wrench_B(v, out.command.rotor_speeds, out.command.tilts);
  const Eigen::Vector3d weight_B = v.mass * v.gravity * world_up_B(e);
  CHECK((w.f_B - weight_B).norm() < 1e-12);
  CHECK(w.tau_B.norm() < 1e-12);
  CHECK(rest_attitude_feasible(v, allocator, e));
}

TEST_CASE("an attitude outside the tilt limits is not feasible at rest", "[full_pose]") {
  Vehicle v = test_vehicle();
  v.actuators.min_tilt = deg_to_rad(-45);
  v.actuators.max_tilt = deg_to_rad(45);
  const WrenchAllocator allocator(v);
  // docs/control.md §1 and issue 12: about 37.8 deg of pure pitch can be held with +-45 deg.
  CHECK(rest_attitude_feasible(v, allocator, {0, deg_to_rad(30), 0}));
  CHECK_FALSE(rest_attitude_feasible(v, allocator, {0, deg_to_rad(50), 0}));
}
