#include "tiltsim/model/paper_dynamics.hpp"

#include <cmath>
#include <limits>

namespace tiltsim {

Eigen::Vector3d paper_rotor_force_W(const EulerAngles& e, const RotorVector& F,
                                    const RotorVector& tilts) {
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
  const double cp = std::cos(e.yaw), sp = std::sin(e.yaw);
  const double s1 = std::sin(tilts[0]), s2 = std::sin(tilts[1]), s3 = std::sin(tilts[2]),
               s4 = std::sin(tilts[3]);
  const double c1 = std::cos(tilts[0]), c2 = std::cos(tilts[1]), c3 = std::cos(tilts[2]),
               c4 = std::cos(tilts[3]);
  // Eq. (F1), the corrected Eq. (8) in the pinned layout. In B the rotors push along
  // (F4 s4 - F2 s2, F1 s1 - F3 s3, sum F_i c_i); each row multiplies these by the row of Eq. (1).
  const double vertical = F[0] * c1 + F[1] * c2 + F[2] * c3 + F[3] * c4;
  const double x = F[0] * s1 * (cp * st * sf - sp * cf) - F[1] * s2 * cp * ct -
                   F[2] * s3 * (cp * st * sf - sp * cf) + F[3] * s4 * cp * ct +
                   vertical * (cp * st * cf + sp * sf);
  const double y = F[0] * s1 * (sp * st * sf + cp * cf) - F[1] * s2 * sp * ct -
                   F[2] * s3 * (sp * st * sf + cp * cf) + F[3] * s4 * sp * ct +
                   vertical * (sp * st * cf - cp * sf);
  const double z = F[0] * s1 * ct * sf + F[1] * s2 * st - F[2] * s3 * ct * sf - F[3] * s4 * st +
                   vertical * ct * cf;
  return {x, y, z};
}

Eigen::Vector3d paper_rotor_torque_B(double l, const RotorVector& F, const RotorVector& M,
                                     const RotorVector& tilts) {
  const double s1 = std::sin(tilts[0]), s2 = std::sin(tilts[1]), s3 = std::sin(tilts[2]),
               s4 = std::sin(tilts[3]);
  const double c1 = std::cos(tilts[0]), c2 = std::cos(tilts[1]), c3 = std::cos(tilts[2]),
               c4 = std::cos(tilts[3]);
  // Eq. (F2): Eq. (9)'s torques with rotors 1 and 3 on x, 2 and 4 on y, drag left out (it is
  // applied on the Euler rates, Eq. (F3)).
  return {l * (F[1] * c2 - F[3] * c4) + (M[1] * s2 - M[3] * s4),
          l * (F[2] * c3 - F[0] * c1) + (M[0] * s1 - M[2] * s3),
          l * (F[0] * s1 + F[1] * s2 + F[2] * s3 + F[3] * s4) +
              (M[0] * c1 - M[1] * c2 + M[2] * c3 - M[3] * c4)};
}

Eigen::Vector3d euler_rates_from_body_rates(const EulerAngles& e, const Eigen::Vector3d& w) {
  // Eq. (F4): the inverse of Eq. (M4).
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), tt = std::tan(e.pitch);
  return {w.x() + sf * tt * w.y() + cf * tt * w.z(),  //
          cf * w.y() - sf * w.z(),                    //
          (sf * w.y() + cf * w.z()) / ct};
}

Eigen::Vector3d body_rate_derivative(const EulerAngles& e, const Eigen::Vector3d& eta_dot,
                                     const Eigen::Vector3d& eta_ddot) {
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
  const double phi_dot = eta_dot.x(), theta_dot = eta_dot.y(), psi_dot = eta_dot.z();
  // Eq. (F5): d/dt (E eta_dot) with E of Eq. (M4).
  const Eigen::Vector3d E_dot_eta_dot(
      -ct * theta_dot * psi_dot,
      -sf * phi_dot * theta_dot + (cf * ct * phi_dot - sf * st * theta_dot) * psi_dot,
      -cf * phi_dot * theta_dot - (sf * ct * phi_dot + cf * st * theta_dot) * psi_dot);
  return euler_rates_to_body_rates(e) * eta_ddot + E_dot_eta_dot;
}

namespace {

// The derivative with the drag on `v_drag_W` (v_WB in still air, v_WB - v_wind_W in wind) and,
// when not null, the extra force `f_extra_W` in W.
inline StateDot paper_derivative_with(const Vehicle& vehicle, const State& state,
                                      const ActuatorValues& applied,
                                      const Eigen::Vector3d& tau_extra_B,
                                      const Eigen::Vector3d& v_drag_W,
                                      const Eigen::Vector3d* f_extra_W) {
  const EulerAngles attitude = euler_from_quaternion(state.q_WB);
  if (std::abs(std::cos(attitude.pitch)) < kPaperModelMinCosPitch) {
    // Outside the Euler-angle chart of Eq. (9): the model is undefined there, and says so.
    StateDot undefined;
    undefined.w_dot.setConstant(std::numeric_limits<double>::quiet_NaN());
    return undefined;
  }
  const RotorVector w2 = applied.rotor_speeds.cwiseProduct(applied.rotor_speeds);
  const RotorVector thrusts = vehicle.thrust_coefficient * w2;  // Eq. (3)
  const RotorVector moments = vehicle.torque_coefficient * w2;  // Eq. (5)
  const Eigen::Vector3d& w = state.w_WB_B;

  StateDot d;
  d.p_dot = state.v_WB;
  // Eq. (8) as Eq. (F1), with the drag and gravity of Eq. (2).
  Eigen::Vector3d f_W = paper_rotor_force_W(attitude, thrusts, applied.tilts) -
                        vehicle.linear_drag.cwiseProduct(v_drag_W) -
                        Eigen::Vector3d(0.0, 0.0, vehicle.mass * vehicle.gravity);
  if (f_extra_W != nullptr) f_W += *f_extra_W;
  d.v_dot = f_W / vehicle.mass;
  // The attitude moves with eta_dot; as a quaternion that is q_dot = 1/2 q (x) (0, E eta_dot).
  const Eigen::Quaterniond w_quat(0.0, w.x(), w.y(), w.z());
  d.q_dot = 0.5 * (state.q_WB * w_quat).coeffs();
  // Eq. (9) as Eq. (F3): I eta_ddot = tau - C' eta_dot, no w x (J w) coupling.
  const Eigen::Vector3d eta_dot = euler_rates_from_body_rates(attitude, w);
  const Eigen::Vector3d tau =
      paper_rotor_torque_B(vehicle.arm_length, thrusts, moments, applied.tilts) + tau_extra_B -
      vehicle.angular_drag.cwiseProduct(eta_dot);
  const Eigen::Vector3d eta_ddot = tau.cwiseQuotient(vehicle.inertia);
  d.w_dot = body_rate_derivative(attitude, eta_dot, eta_ddot);  // Eq. (F5)
  return d;
}

}  // namespace

StateDot paper_derivative(const Vehicle& vehicle, const State& state, const ActuatorValues& applied,
                          const Eigen::Vector3d& tau_extra_B) {
  return paper_derivative_with(vehicle, state, applied, tau_extra_B, state.v_WB, nullptr);
}

StateDot paper_derivative_in_wind(const Vehicle& vehicle, const State& state,
                                  const ActuatorValues& applied, const Eigen::Vector3d& tau_extra_B,
                                  const Eigen::Vector3d& f_extra_W,
                                  const Eigen::Vector3d& v_wind_W) {
  return paper_derivative_with(vehicle, state, applied, tau_extra_B, state.v_WB - v_wind_W,
                               &f_extra_W);
}

}  // namespace tiltsim
