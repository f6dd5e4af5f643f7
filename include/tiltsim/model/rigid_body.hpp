// Equations of motion: a pure function from (vehicle, state, applied actuators) to the state's
// time derivative. No allocation, no I/O.
#pragma once

#include "tiltsim/core/state.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// Rigid-body model, docs/model.md Eq. (M8)-(M10):
//   p_dot = v_WB
//   m v_dot = R_WB f_B - m g e_z - diag(C) v_WB
//   q_dot = 1/2 q_WB (x) (0, w_WB_B)
//   J w_dot = tau_B - diag(C') w_WB_B - w_WB_B x (J w_WB_B)
StateDot rigid_body_derivative(const Vehicle& vehicle, const State& state,
                               const ActuatorValues& applied);

// The same with the body wrench given: `wrench_B` is everything but drag, gravity and the
// w x (J w) coupling (the rotor wrench of Eq. (M7), plus rotor gyroscopic torques).
StateDot rigid_body_derivative(const Vehicle& vehicle, const State& state, const Wrench& wrench_B);

// The same in wind: the linear drag acts on the velocity relative to the air,
// -diag(C) (v_WB - v_wind_W), docs/model.md Eq. (W2). With v_wind_W = 0 it equals the above.
StateDot rigid_body_derivative_in_wind(const Vehicle& vehicle, const State& state,
                                       const Wrench& wrench_B, const Eigen::Vector3d& v_wind_W);

}  // namespace tiltsim
