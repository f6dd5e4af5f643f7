#include "tiltsim/model/vehicle_model.hpp"

#include "tiltsim/core/unreachable.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/ground.hpp"
#include "tiltsim/model/paper_dynamics.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/model/rotor_gyro.hpp"

namespace tiltsim {

namespace {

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

// The fault paths (docs/faults.md Eq. (X1)): rotor i's thrust and reaction torque scaled by e_i.
StateDot faulty_rigid_body_derivative(const Vehicle& vehicle, const State& state,
                                      const ActuatorDrive& drive,
                                      const RotorVector& effectiveness) {
  const ActuatorValues& actual = state.actuators;
  const ActuatorRates rates = actuator_rates(vehicle.actuators, actual, drive);
  Wrench wrench = rotor_wrench_B(vehicle, actual.rotor_speeds, actual.tilts, effectiveness);
  if (vehicle.actuators.rotor_inertia > 0.0) {
    wrench.tau_B +=
        rotor_gyroscopic_torque_B(vehicle.actuators.rotor_inertia, actual, rates, state.w_WB_B);
  }
  StateDot d = rigid_body_derivative(vehicle, state, wrench);
  d.rotor_speeds_dot = rates.rotor_accelerations;
  d.tilts_dot = rates.tilt_rates;
  return d;
}

// The paper form takes thrust Kf w^2 and moment Km w^2 from the speeds: the speeds sqrt(e_i) w_i
// give e_i Kf w_i^2 (to rounding; exact for e = 0, 1/4, 1); the gyroscopic torque keeps the
// actual speeds.
StateDot faulty_paper_derivative(const Vehicle& vehicle, const State& state,
                                 const ActuatorDrive& drive, const RotorVector& effectiveness) {
  const ActuatorValues& actual = state.actuators;
  const ActuatorRates rates = actuator_rates(vehicle.actuators, actual, drive);
  Eigen::Vector3d tau_extra = Eigen::Vector3d::Zero();
  if (vehicle.actuators.rotor_inertia > 0.0) {
    tau_extra =
        rotor_gyroscopic_torque_B(vehicle.actuators.rotor_inertia, actual, rates, state.w_WB_B);
  }
  ActuatorValues thrusting = actual;
  thrusting.rotor_speeds = effectiveness.cwiseSqrt().cwiseProduct(actual.rotor_speeds);
  StateDot d = paper_derivative(vehicle, state, thrusting, tau_extra);
  d.rotor_speeds_dot = rates.rotor_accelerations;
  d.tilts_dot = rates.tilt_rates;
  return d;
}

// True when the rotors' wrench is the same at every point of a step: the actuators are held over
// it (actuators_held_over_step) and no rotor inertia couples the body rates into the torque. A
// rigid-body step may then compute rotor_wrench_B once and use rigid_body_derivative(vehicle,
// state, wrench) at each integrator stage: the same derivative, with zero actuator rates.
bool rotor_wrench_held_over_step(const Vehicle& vehicle) {
  return actuators_held_over_step(vehicle.actuators) && !(vehicle.actuators.rotor_inertia > 0.0);
}

// The stages of StepDerivative, one per model (each a direct call of its derivative).
StateDot rigid_body_stage(const Vehicle& vehicle, const State& state, const ActuatorDrive& drive,
                          const Wrench& /*held*/, const RotorVector& /*effectiveness*/) {
  return rigid_body_vehicle_derivative(vehicle, state, drive);
}
StateDot paper_stage(const Vehicle& vehicle, const State& state, const ActuatorDrive& drive,
                     const Wrench& /*held*/, const RotorVector& /*effectiveness*/) {
  return paper_vehicle_derivative(vehicle, state, drive);
}
StateDot held_wrench_stage(const Vehicle& vehicle, const State& state,
                           const ActuatorDrive& /*drive*/, const Wrench& held,
                           const RotorVector& /*effectiveness*/) {
  return rigid_body_derivative(vehicle, state, held);
}
StateDot faulty_rigid_body_stage(const Vehicle& vehicle, const State& state,
                                 const ActuatorDrive& drive, const Wrench& /*held*/,
                                 const RotorVector& effectiveness) {
  return faulty_rigid_body_derivative(vehicle, state, drive, effectiveness);
}
StateDot faulty_paper_stage(const Vehicle& vehicle, const State& state, const ActuatorDrive& drive,
                            const Wrench& /*held*/, const RotorVector& effectiveness) {
  return faulty_paper_derivative(vehicle, state, drive, effectiveness);
}

}  // namespace

VehicleDerivativeFn vehicle_derivative_for(DynamicsModel model) {
  switch (model) {
    case DynamicsModel::kPaper:
      return &paper_vehicle_derivative;
    case DynamicsModel::kRigidBody:
      return &rigid_body_vehicle_derivative;
  }
  unreachable();
}

StepDerivative::StepDerivative(const Vehicle& vehicle, DynamicsModel model, bool ground)
    : vehicle_(vehicle),
      whole_(vehicle_derivative_for(model)),
      wrench_held_(model == DynamicsModel::kRigidBody && rotor_wrench_held_over_step(vehicle)),
      stage_(wrench_held_                     ? &held_wrench_stage
             : model == DynamicsModel::kPaper ? &paper_stage
                                              : &rigid_body_stage),
      ground_(ground),
      model_(model) {}

void StepDerivative::set_rotor_effectiveness(const RotorVector& effectiveness) {
  effectiveness_ = effectiveness;
  faulty_ = true;
  // The held wrench (begin_step) is computed with the effectiveness; the other stages switch.
  if (!wrench_held_) {
    stage_ = model_ == DynamicsModel::kPaper ? &faulty_paper_stage : &faulty_rigid_body_stage;
  }
}

void StepDerivative::ground_contact(const State& start, State& next) const {
  if (!ground_ || !in_ground_contact(next)) return;
  // docs/model.md, "Ground": resting or lifting, by the vertical acceleration at rest there.
  const State resting = resting_on_ground(start, next);
  const double a_z =
      !faulty_ ? whole_(vehicle_, resting, *drive_).v_dot.z()
      : model_ == DynamicsModel::kPaper
          ? faulty_paper_derivative(vehicle_, resting, *drive_, effectiveness_).v_dot.z()
          : faulty_rigid_body_derivative(vehicle_, resting, *drive_, effectiveness_).v_dot.z();
  next = tiltsim::ground_contact(start, next, a_z);
}

}  // namespace tiltsim
