#include "tiltsim/control/full_pose_controller.hpp"

#include <cmath>

namespace tiltsim {
namespace {

// vee: the vector of a skew-symmetric matrix, vee(a^) = a (Lee et al. 2010, Sec. II).
Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

}  // namespace

AttitudeTarget attitude_target(const EulerAngles& attitude, const EulerAngles& attitude_rate) {
  AttitudeTarget target;
  target.R_WD = rotation_from_euler(attitude);  // Eq. (1)
  const double sf = std::sin(attitude.roll), cf = std::cos(attitude.roll);
  const double st = std::sin(attitude.pitch), ct = std::cos(attitude.pitch);
  const double df = attitude_rate.roll, dt = attitude_rate.pitch, dp = attitude_rate.yaw;
  // (C12): w_d = E(phi, theta) e_dot, docs/model.md Eq. (M4), with E as in frames.cpp.
  target.w_WD_D = {df - st * dp, cf * dt + sf * ct * dp, -sf * dt + cf * ct * dp};
  // (C12): dw_d = E_dot e_dot (+ E e_ddot, zero within a linear segment), E_dot = dE/dphi phi_dot
  // + dE/dtheta theta_dot.
  target.dw_WD_D = {-ct * dt * dp,                                          //
                    -sf * df * dt + cf * ct * df * dp - sf * st * dt * dp,  //
                    -cf * df * dt - sf * ct * df * dp - cf * st * dt * dp};
  return target;
}

Eigen::Vector3d position_force_W(const Vehicle& vehicle, const FullPoseGains& gains,
                                 const ReferenceSample& reference, const State& state) {
  // (C10): the PD of Eq. (23) with the reference's acceleration, and gravity compensated.
  const Eigen::Vector3d a_des = reference.a +
                                gains.kp_position.cwiseProduct(reference.p - state.p_WB) +
                                gains.kd_position.cwiseProduct(reference.v - state.v_WB) +
                                Eigen::Vector3d(0.0, 0.0, vehicle.gravity);
  return vehicle.mass * a_des;
}

AttitudeError attitude_error(const AttitudeTarget& target, const Eigen::Matrix3d& R_WB,
                             const Eigen::Vector3d& w_WB_B) {
  // (C11), Lee et al. (2010) Eq. (10)-(11).
  const Eigen::Matrix3d R_BD = R_WB.transpose() * target.R_WD;  // R^T R_d
  AttitudeError e;
  e.e_R = 0.5 * vee(R_BD.transpose() - R_BD);  // R_d^T R - R^T R_d = (R^T R_d)^T - R^T R_d
  e.e_w = w_WB_B - R_BD * target.w_WD_D;
  return e;
}

Eigen::Vector3d attitude_torque_B(const Vehicle& vehicle, const FullPoseGains& gains,
                                  const AttitudeTarget& target, const Eigen::Matrix3d& R_WB,
                                  const Eigen::Vector3d& w_WB_B) {
  // (C13), Lee et al. (2010) Eq. (16), with K_R = J diag(kp_attitude), K_w = J diag(kd_attitude).
  const Eigen::Matrix3d R_BD = R_WB.transpose() * target.R_WD;
  const Eigen::Vector3d w_d_B = R_BD * target.w_WD_D;  // R^T R_d w_d
  const Eigen::Vector3d e_R = 0.5 * vee(R_BD.transpose() - R_BD);
  const Eigen::Vector3d e_w = w_WB_B - w_d_B;
  const Eigen::Vector3d& J = vehicle.inertia;
  const Eigen::Vector3d pd =
      gains.kp_attitude.cwiseProduct(e_R) + gains.kd_attitude.cwiseProduct(e_w);
  const Eigen::Vector3d feedforward = w_WB_B.cross(w_d_B) - R_BD * target.dw_WD_D;
  return -J.cwiseProduct(pd) + w_WB_B.cross(J.cwiseProduct(w_WB_B)) - J.cwiseProduct(feedforward);
}

FullPoseOutput full_pose_controller(const Vehicle& vehicle, const FullPoseGains& gains,
                                    const WrenchAllocator& allocator,
                                    const ReferenceSample& reference, const AttitudeTarget& target,
                                    const RotorVector& previous_tilts, const State& state) {
  const Eigen::Matrix3d R_WB = state.q_WB.toRotationMatrix();
  FullPoseOutput out;
  // (C14): the body wrench, f_B = R_WB^T f_W, and the allocation.
  out.desired_B.f_B = R_WB.transpose() * position_force_W(vehicle, gains, reference, state);
  out.desired_B.tau_B = attitude_torque_B(vehicle, gains, target, R_WB, state.w_WB_B);
  const AllocationResult allocation = allocator.allocate(out.desired_B, previous_tilts);
  out.command = allocation.command;
  out.achieved_B = allocation.achieved_B;
  out.saturated = allocation.saturated;
  out.attitude = euler_from_quaternion(state.q_WB);
  return out;
}

bool rest_attitude_feasible(const Vehicle& vehicle, const WrenchAllocator& allocator,
                            const EulerAngles& attitude) {
  Wrench rest;
  rest.f_B = vehicle.mass * vehicle.gravity * world_up_B(attitude);  // m g R_WB^T e_z
  return !allocator.allocate(rest, RotorVector::Zero()).saturated;
}

}  // namespace tiltsim
