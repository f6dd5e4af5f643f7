#include "tiltsim/control/paper_controller.hpp"

#include <algorithm>
#include <cmath>

#include "tiltsim/model/allocation.hpp"

namespace tiltsim {

ControllerFeedforward controller_feedforward(const Vehicle& vehicle,
                                             const ReferenceSample& reference,
                                             const ActuatorValues& hover) {
  const EulerAngles& hover_attitude = reference.attitude;  // phi_h^des, theta_h^des, psi_T
  ControllerFeedforward ff;
  ff.cos_yaw = std::cos(hover_attitude.yaw);
  ff.sin_yaw = std::sin(hover_attitude.yaw);
  ff.cos_pitch = std::cos(hover_attitude.pitch);

  // Body-rate reference: the rates of the hover-attitude reference (p^des, q^des, r^des of
  // Eq. (20)), docs/model.md Eq. (M4).
  ff.w_des = euler_rates_to_body_rates(hover_attitude) *
             Eigen::Vector3d(reference.attitude_rate.roll, reference.attitude_rate.pitch,
                             reference.attitude_rate.yaw);

  // Collective, docs/model.md Eq. (M15): the vertical row of Eq. (8) linearised about the
  // operating point, m dz_ddot = 2 Kf sum_i w_i* (e_z . R_WB a_i*) dw_f.
  const Eigen::Vector3d up_B = world_up_B(hover_attitude);
  double vertical_gain = 0.0;  // [N/(rad/s)]
  for (int i = 0; i < kNumRotors; ++i) {
    vertical_gain += 2.0 * vehicle.thrust_coefficient * hover.rotor_speeds[i] *
                     up_B.dot(thrust_axis_B(i, hover.tilts[i]));
  }
  ff.vertical_gain = vertical_gain;
  return ff;
}

ControlOutput paper_controller(const Vehicle& vehicle, const Gains& gains,
                               const ReferenceSample& reference, const ActuatorValues& hover,
                               const ControllerFeedforward& feedforward, const State& state) {
  const EulerAngles attitude = euler_from_quaternion(state.q_WB);
  const Eigen::Vector3d& w = state.w_WB_B;
  const EulerAngles& hover_attitude = reference.attitude;  // phi_h^des, theta_h^des, psi_T

  // Eq. (23): commanded acceleration from the position PD.
  const Eigen::Vector3d kp(gains.kp_x, gains.kp_y, gains.kp_z);
  const Eigen::Vector3d kd(gains.kd_x, gains.kd_y, gains.kd_z);
  const Eigen::Vector3d a_des = reference.a + kd.cwiseProduct(reference.v - state.v_WB) +
                                kp.cwiseProduct(reference.p - state.p_WB);

  // Eq. (24) as derived in docs/model.md Eq. (M13) (erratum E7): linearising R_WB f_B about the
  // hover attitude gives  a_x = g (c_psi theta~ + s_psi c_theta_h phi~),
  //                       a_y = g (s_psi theta~ - c_psi c_theta_h phi~).
  const double g = vehicle.gravity;
  const double c_psi = feedforward.cos_yaw, s_psi = feedforward.sin_yaw;
  const double limit = gains.max_attitude_correction;
  const double theta_corr = std::clamp((c_psi * a_des.x() + s_psi * a_des.y()) / g, -limit, limit);
  const double phi_corr = std::clamp(
      (s_psi * a_des.x() - c_psi * a_des.y()) / (g * feedforward.cos_pitch), -limit, limit);

  // Eq. (25).
  ControlOutput out;
  out.attitude = attitude;
  out.attitude_des = {hover_attitude.roll + phi_corr, hover_attitude.pitch + theta_corr,
                      hover_attitude.yaw};

  // Eq. (20): attitude PD -> rotor-speed deviations.
  const Eigen::Vector3d& w_des = feedforward.w_des;
  const double dw_phi =
      gains.kp_phi * (out.attitude_des.roll - attitude.roll) + gains.kd_phi * (w_des.x() - w.x());
  const double dw_theta = gains.kp_theta * (out.attitude_des.pitch - attitude.pitch) +
                          gains.kd_theta * (w_des.y() - w.y());
  const double dw_psi = gains.kp_psi * wrap_angle(out.attitude_des.yaw - attitude.yaw) +
                        gains.kd_psi * (w_des.z() - w.z());

  // Eq. (22): tilt deviations; Eq. (21) as corrected (erratum E5): pairs stay parallel.
  const double d_phi_h =
      gains.kp_phi_h * (hover_attitude.roll - attitude.roll) - gains.kd_phi_h * w.x();
  const double d_theta_h =
      gains.kp_theta_h * (hover_attitude.pitch - attitude.pitch) - gains.kd_theta_h * w.y();
  out.command.tilts = hover.tilts + pair_tilts(d_phi_h, d_theta_h);

  // Collective (feedforward.vertical_gain, docs/model.md Eq. (M15)).
  const double dw_f = vehicle.mass * a_des.z() / feedforward.vertical_gain;

  // Eq. (19): mixing about the operating point's speeds.
  out.command.rotor_speeds =
      hover.rotor_speeds + mixing_matrix() * Eigen::Vector4d(dw_f, dw_phi, dw_theta, dw_psi);
  return out;
}

ControlOutput paper_controller(const Vehicle& vehicle, const Gains& gains,
                               const ReferenceSample& reference, const ActuatorValues& hover,
                               const State& state) {
  return paper_controller(vehicle, gains, reference, hover,
                          controller_feedforward(vehicle, reference, hover), state);
}

}  // namespace tiltsim
