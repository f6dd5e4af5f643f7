// The paper's own form of the equations of motion (sim.model: paper): translational Eq. (8) with
// its expansion of R_WB f_B corrected and written in the pinned convention, and rotational
// Eq. (9) as the paper simplifies it, Euler-angle accelerations without the w x (J w) coupling:
//   I_x phi_ddot = tau_x - C1' phi_dot,  I_y theta_ddot = tau_y - C2' theta_dot,
//   I_z psi_ddot = tau_z - C3' psi_dot,
// with tau the rotor torque of Eq. (9) in the pinned rotor layout (equal to docs/model.md
// Eq. (M7)) plus any rotor gyroscopic torque. docs/model.md, Eq. (F1)-(F6).
//
// State mapping: the paper's angular state is (phi, theta, psi) and their rates. tiltsim keeps
// the one State of the rigid-body model: the Euler angles are those of q_WB and the body rates are
// w_WB_B = E(phi, theta) eta_dot (Eq. (M4)), so the model returns
//   q_dot = 1/2 q_WB (x) (0, w_WB_B)   (the quaternion rate of eta_dot)
//   w_dot = E eta_ddot + E_dot eta_dot (the body-rate rate of eta_ddot), Eq. (F5),
// the same ODE as the paper's in other coordinates while |pitch| < 90 deg. At pitch = +-90 deg the
// Euler-rate map E is singular; within kPaperModelMinCosPitch of it the derivative is NaN, so
// the run stops (exit 1) instead of producing numbers from an ill-conditioned chart.
#pragma once

#include <Eigen/Core>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// |cos(pitch)| below which the paper model is undefined (pitch within 0.057 deg of +-90 deg).
constexpr double kPaperModelMinCosPitch = 1e-3;

// Eq. (8) expanded, Eq. (F1): the rotor force in W [N] from the attitude, the per-rotor thrusts
// F_i = Kf w_i^2 [N] and the tilts theta_i [rad]. Equals R_WB sum F_i a_i.
Eigen::Vector3d paper_rotor_force_W(const EulerAngles& attitude, const RotorVector& thrusts,
                                    const RotorVector& tilts);

// Eq. (9)'s rotor torques in the pinned layout, Eq. (F2) [N m], from the thrusts F_i [N], the
// reaction moments M_i = Km w_i^2 [N m] and the tilts [rad]. Equals tau_B of Eq. (M7).
Eigen::Vector3d paper_rotor_torque_B(double arm_length, const RotorVector& thrusts,
                                     const RotorVector& moments, const RotorVector& tilts);

// Euler-angle rates from body rates: eta_dot = E(phi, theta)^-1 w_WB_B, Eq. (F4).
Eigen::Vector3d euler_rates_from_body_rates(const EulerAngles& attitude,
                                            const Eigen::Vector3d& w_WB_B);

// Body-rate derivative of given Euler-angle rates and accelerations, Eq. (F5):
// w_dot = E eta_ddot + E_dot(eta, eta_dot) eta_dot.
Eigen::Vector3d body_rate_derivative(const EulerAngles& attitude,
                                     const Eigen::Vector3d& euler_rates,
                                     const Eigen::Vector3d& euler_accelerations);

// The paper model's derivative with `applied` rotor speeds and tilts acting and an extra body
// torque `tau_extra_B` [N m] (rotor gyroscopic terms; zero for ideal rotors).
StateDot paper_derivative(const Vehicle& vehicle, const State& state, const ActuatorValues& applied,
                          const Eigen::Vector3d& tau_extra_B);

// The same in wind: the drag of Eq. (2) on the air-relative velocity v_WB - v_wind_W
// (docs/model.md Eq. (W2)), and an extra force `f_extra_W` [N] in W (rotor drag, rotor_drag.hpp).
StateDot paper_derivative_in_wind(const Vehicle& vehicle, const State& state,
                                  const ActuatorValues& applied, const Eigen::Vector3d& tau_extra_B,
                                  const Eigen::Vector3d& f_extra_W,
                                  const Eigen::Vector3d& v_wind_W);

}  // namespace tiltsim
