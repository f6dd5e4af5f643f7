// The vehicle model of a run: actuator dynamics -> rotor wrench and gyroscopic torques -> the
// selected equations of motion (sim.model: rigid_body | paper). Chosen once per run as a plain
// function; the per-rotor work is inline in each.
#pragma once

#include <optional>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

enum class DynamicsModel {
  kRigidBody,  // Newton-Euler rigid body with the quaternion, docs/model.md Eq. (M8)-(M10)
  kPaper,      // the paper's Eq. (8)-(9) form, paper_dynamics.hpp
};

inline constexpr EnumNames<DynamicsModel, 2> kDynamicsModelNames = {{
    {DynamicsModel::kRigidBody, "rigid_body"},
    {DynamicsModel::kPaper, "paper"},
}};
static_assert(lists_each_enumerator_in_order(kDynamicsModelNames));

constexpr std::optional<DynamicsModel> dynamics_model_from_name(std::string_view name) {
  return enum_from_name(kDynamicsModelNames, name);
}
constexpr std::string_view dynamics_model_name(DynamicsModel model) {
  return enum_name(kDynamicsModelNames, model);
}

// The whole derivative at `state` over a step whose actuators follow `drive`: actual rotor speeds
// and tilts from the state, their rates (actuators.hpp), the rotor wrench (Eq. (M7)) and, with
// rotor inertia, the gyroscopic torque (rotor_gyro.hpp), then the body model. Pure.
using VehicleDerivativeFn = StateDot (*)(const Vehicle& vehicle, const State& state,
                                         const ActuatorDrive& drive);

VehicleDerivativeFn vehicle_derivative_for(DynamicsModel model);

// True when the rotors' wrench is the same at every point of a step: the actuators are held over
// it (actuators_held_over_step) and no rotor inertia couples the body rates into the torque. A
// rigid-body step may then compute rotor_wrench_B once and use rigid_body_derivative(vehicle,
// state, wrench) at each integrator stage: the same derivative, with zero actuator rates.
bool rotor_wrench_held_over_step(const Vehicle& vehicle);

StateDot rigid_body_vehicle_derivative(const Vehicle& vehicle, const State& state,
                                       const ActuatorDrive& drive);
StateDot paper_vehicle_derivative(const Vehicle& vehicle, const State& state,
                                  const ActuatorDrive& drive);

}  // namespace tiltsim
