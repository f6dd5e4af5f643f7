// Gyroscopic and reaction torques of the spinning, tilting rotors on the body.
// docs/model.md, "Gyroscopic terms", Eq. (F14)-(F17).
//
// Rotor i spins about its thrust axis opposite to its reaction torque sigma_i Km w_i^2 a_i (the
// paper, Sec. II-A: "the moment produced by a propeller on the vehicle is directed opposite to
// the direction of rotation"), so its spin angular momentum in B is
//   h_i = -sigma_i Jr w_i a_i(theta_i)                                              Eq. (F14)
// and, with the rotors' transverse inertia counted in J, the angular momentum of body and rotors is
// J w + sum h_i. Its balance in B gives the torque of the rotors on the body
//   tau_gyro_B = -sum (h_dot_i + w_WB_B x h_i),                                      Eq. (F16)
//   h_dot_i = -sigma_i Jr (w_dot_i a_i + w_i (da_i/dtheta_i) theta_dot_i)            Eq. (F15)
// (spin-up reaction, tilt-rate gyroscopic term, body-rate gyroscopic term).
#pragma once

#include <Eigen/Core>

#include "tiltsim/core/state.hpp"
#include "tiltsim/model/actuators.hpp"

namespace tiltsim {

// da_i/dtheta_i in B for rotor `index` (0-based) at tilt `tilt` [rad]: the derivative of
// thrust_axis_B (allocation.hpp).
Eigen::Vector3d thrust_axis_tilt_derivative_B(int index, double tilt);

// sum_i h_i [kg m^2/s] in B, Eq. (F14).
Eigen::Vector3d rotor_angular_momentum_B(double rotor_inertia, const ActuatorValues& actual);

// tau_gyro_B [N m], Eq. (F16).
Eigen::Vector3d rotor_gyroscopic_torque_B(double rotor_inertia, const ActuatorValues& actual,
                                          const ActuatorRates& rates,
                                          const Eigen::Vector3d& w_WB_B);

}  // namespace tiltsim
