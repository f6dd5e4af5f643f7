// Rotor drag, the H-force: a rotor moving edgewise through the air feels a force against its
// in-plane airspeed, proportional to its speed (blade flapping and induced drag, lumped):
//   H_i = -k_h w_i (I - a_i a_i^T) v_i,   v_i = R_WB^T (v_WB - v_wind_W) + w_WB_B x r_i,
// acting at hub i (torque r_i x H_i). docs/model.md Eq. (W12)-(W13); Mahony, Kumar, Corke,
// "Multirotor aerial vehicles", IEEE RAM 19(3), 2012, Sec. "Rotor drag"; Martin and Salaun, ICRA
// 2010; RotorPy's rotor drag (H = -w_i K_d v_i at each hub) in the same form. k_h is the vehicle's
// rotor_drag_coefficient [N/((m/s)(rad/s))]; 0 (the default) switches it off.
#pragma once

#include <Eigen/Core>
#include <array>

#include "tiltsim/core/state.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// The wrench of the four rotors' H-forces about the centre of mass, in B, for the actual rotor
// speeds and tilts `actual`, the air-relative velocity `v_air_B` [m/s] of the centre of mass in B
// and the body rates `w_WB_B` [rad/s].
Wrench rotor_drag_wrench_B(const Vehicle& vehicle, const ActuatorValues& actual,
                           const Eigen::Vector3d& v_air_B, const Eigen::Vector3d& w_WB_B);

// The same with the axes of actual.tilts given (held over a step: no trigonometry per stage).
Wrench rotor_drag_wrench_B(const Vehicle& vehicle, const ActuatorValues& actual,
                           const RotorAxes& axes, const Eigen::Vector3d& v_air_B,
                           const Eigen::Vector3d& w_WB_B);

}  // namespace tiltsim
