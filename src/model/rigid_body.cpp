#include "tiltsim/model/rigid_body.hpp"

#include "tiltsim/model/allocation.hpp"

namespace tiltsim {

StateDot rigid_body_derivative(const Vehicle& vehicle, const State& state,
                               const ActuatorValues& applied) {
  return rigid_body_derivative(vehicle, state,
                               rotor_wrench_B(vehicle, applied.rotor_speeds, applied.tilts));
}

namespace {

// The derivative with the linear drag on `v_drag_W`: v_WB in still air, v_WB - v_wind_W in wind.
inline StateDot derivative_with_drag_on(const Vehicle& vehicle, const State& state,
                                        const Wrench& rotors, const Eigen::Vector3d& v_drag_W) {
  const Eigen::Matrix3d R_WB = state.q_WB.toRotationMatrix();
  const Eigen::Vector3d& w = state.w_WB_B;

  StateDot d;
  d.p_dot = state.v_WB;
  // Eq. (M8): Newton in W; drag -diag(C) v_W as in Eq. (2), on the air-relative velocity in wind
  // (Eq. (W2)).
  const Eigen::Vector3d f_W = R_WB * rotors.f_B - vehicle.linear_drag.cwiseProduct(v_drag_W) -
                              Eigen::Vector3d(0.0, 0.0, vehicle.mass * vehicle.gravity);
  d.v_dot = f_W / vehicle.mass;
  // Eq. (M9): q_dot = 1/2 q (x) (0, w).
  const Eigen::Quaterniond w_quat(0.0, w.x(), w.y(), w.z());
  d.q_dot = 0.5 * (state.q_WB * w_quat).coeffs();
  // Eq. (M10): Euler's equations in B; rotational drag -diag(C') w as in Eq. (4).
  const Eigen::Vector3d& J = vehicle.inertia;
  const Eigen::Vector3d tau_B =
      rotors.tau_B - vehicle.angular_drag.cwiseProduct(w) - w.cross(J.cwiseProduct(w));
  d.w_dot = tau_B.cwiseQuotient(J);
  return d;
}

}  // namespace

StateDot rigid_body_derivative(const Vehicle& vehicle, const State& state, const Wrench& rotors) {
  return derivative_with_drag_on(vehicle, state, rotors, state.v_WB);
}

StateDot rigid_body_derivative_in_wind(const Vehicle& vehicle, const State& state,
                                       const Wrench& rotors, const Eigen::Vector3d& v_wind_W) {
  return derivative_with_drag_on(vehicle, state, rotors, state.v_WB - v_wind_W);
}

}  // namespace tiltsim
