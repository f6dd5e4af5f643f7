#include "tiltsim/model/vehicle_model.hpp"

#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/model/paper_dynamics.hpp"
#include "tiltsim/model/rotor_gyro.hpp"
#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {

StateDot rigid_body_vehicle_derivative(const Vehicle& vehicle, const State& state,
                                       const ActuatorDrive& drive) {
  const ActuatorValues& actual = state.actuators;
  const ActuatorRates rates = actuator_rates(vehicle.actuators, actual, drive);
  Wrench wrench = rotor_wrench_B(vehicle, actual.rotor_speeds, actual.tilts);
  if (vehicle.actuators.rotor_inertia > 0.0) {
    wrench.tau_B +=
        rotor_gyroscopic_torque_B(vehicle.actuators.rotor_inertia, actual, rates, state.w_WB_B);
  }
  StateDot d = rigid_body_derivative(vehicle, state, wrench);
  d.rotor_speeds_dot = rates.rotor_accelerations;
  d.tilts_dot = rates.tilt_rates;
  return d;
}

StateDot paper_vehicle_derivative(const Vehicle& vehicle, const State& state,
                                  const ActuatorDrive& drive) {
  const ActuatorValues& actual = state.actuators;
  const ActuatorRates rates = actuator_rates(vehicle.actuators, actual, drive);
  Eigen::Vector3d tau_extra = Eigen::Vector3d::Zero();
  if (vehicle.actuators.rotor_inertia > 0.0) {
    tau_extra =
        rotor_gyroscopic_torque_B(vehicle.actuators.rotor_inertia, actual, rates, state.w_WB_B);
  }
  StateDot d = paper_derivative(vehicle, state, actual, tau_extra);
  d.rotor_speeds_dot = rates.rotor_accelerations;
  d.tilts_dot = rates.tilt_rates;
  return d;
}

bool rotor_wrench_held_over_step(const Vehicle& vehicle) {
  return actuators_held_over_step(vehicle.actuators) && !(vehicle.actuators.rotor_inertia > 0.0);
}

VehicleDerivativeFn vehicle_derivative_for(DynamicsModel model) {
  switch (model) {
    case DynamicsModel::kPaper:
      return &paper_vehicle_derivative;
    case DynamicsModel::kRigidBody:
      return &rigid_body_vehicle_derivative;
  }
  unreachable();
}

}  // namespace tiltsim
