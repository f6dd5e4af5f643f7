// Flat ground at z = 0 (sim.ground: true, the default): a contact constraint applied after each
// integrator step. docs/model.md, "Ground", Eq. (F18)-(F19).
//
// A step that ends above z = 0 is left untouched, so free flight above the ground is bit-for-bit
// that of sim.ground: false. A step that ends below z = 0, or at z = 0 moving down, is a contact:
//   - resting (the vertical acceleration the vehicle would have at rest there is <= 0): the
//     contact is perfectly inelastic and sticky. The vehicle sits at z = 0 with zero velocity and
//     zero body rates, keeping the horizontal position and attitude it had at the start of the
//     step (no bounce, no sinking, no sliding, no tipping);
//   - lifting (that acceleration is > 0): z = 0 and vz = max(vz, 0); the rest flies on.
// The constraint acts between steps only; RK4's intermediate stages may dip below z = 0.
#pragma once

#include "tiltsim/core/state.hpp"

namespace tiltsim {

// True when `next` (a state after a step) is below the ground or on it and moving down.
bool in_ground_contact(const State& next);

// The state of a vehicle resting on the ground after a step from `previous` to `next`:
// previous's horizontal position and attitude at z = 0, at rest, with next's actuators.
State resting_on_ground(const State& previous, const State& next);

// Applies the contact to `next` (in_ground_contact(next)). `vertical_acceleration_at_rest` [m/s^2]
// is v_dot.z of the vehicle derivative at resting_on_ground(previous, next).
State ground_contact(const State& previous, const State& next,
                     double vertical_acceleration_at_rest);

}  // namespace tiltsim
