#include "tiltsim/model/vehicle_model.hpp"

#include "tiltsim/core/unreachable.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/ground.hpp"
#include "tiltsim/model/paper_dynamics.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/model/rotor_drag.hpp"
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

// True when the rotors' wrench is the same at every point of a step: the actuators are held over
// it (actuators_held_over_step) and no rotor inertia couples the body rates into the torque. A
// rigid-body step may then compute rotor_wrench_B once and use rigid_body_derivative(vehicle,
// state, wrench) at each integrator stage: the same derivative, with zero actuator rates.
bool rotor_wrench_held_over_step(const Vehicle& vehicle) {
  return actuators_held_over_step(vehicle.actuators) && !(vehicle.actuators.rotor_inertia > 0.0);
}

// The stages of StepDerivative, one per model (each a direct call of its derivative).
StateDot rigid_body_stage(const Vehicle& vehicle, const State& state, const ActuatorDrive& drive,
                          const StepDerivative::HeldStep& /*held*/,
                          const Eigen::Vector3d& /*v_wind_W*/) {
  return rigid_body_vehicle_derivative(vehicle, state, drive);
}
StateDot paper_stage(const Vehicle& vehicle, const State& state, const ActuatorDrive& drive,
                     const StepDerivative::HeldStep& /*held*/,
                     const Eigen::Vector3d& /*v_wind_W*/) {
  return paper_vehicle_derivative(vehicle, state, drive);
}
StateDot held_wrench_stage(const Vehicle& vehicle, const State& state,
                           const ActuatorDrive& /*drive*/, const StepDerivative::HeldStep& held,
                           const Eigen::Vector3d& /*v_wind_W*/) {
  return rigid_body_derivative(vehicle, state, held.rotors);
}

// ---- in wind or with rotor drag (docs/model.md, "Wind and turbulence") --------------------

// The rotors' H-force wrench in B (rotor_drag.hpp); zero without rotor drag.
Wrench rotor_drag(const Vehicle& vehicle, const State& state, const Eigen::Vector3d& v_wind_W) {
  if (!(vehicle.rotor_drag_coefficient > 0.0)) return Wrench{};
  const Eigen::Vector3d v_air_B = state.q_WB.conjugate() * (state.v_WB - v_wind_W);
  return rotor_drag_wrench_B(vehicle, state.actuators, v_air_B, state.w_WB_B);
}

void add(Wrench& to, const Wrench& w) {
  to.f_B += w.f_B;
  to.tau_B += w.tau_B;
}

// The general stages: in wind, with rotor drag, or after a rotor fault (each rotor's thrust and
// reaction torque scaled by its effectiveness e_i, docs/faults.md Eq. (X1); e_i = 1 scales by
// exactly 1, so a healthy rotor gives the same bits).
StateDot rigid_body_air_stage(const Vehicle& vehicle, const State& state,
                              const ActuatorDrive& drive, const StepDerivative::HeldStep& held,
                              const Eigen::Vector3d& v_wind_W) {
  const ActuatorValues& actual = state.actuators;
  const ActuatorRates rates = actuator_rates(vehicle.actuators, actual, drive);
  Wrench wrench = rotor_wrench_B(vehicle, actual.rotor_speeds, actual.tilts, held.effectiveness);
  if (vehicle.actuators.rotor_inertia > 0.0) {
    wrench.tau_B +=
        rotor_gyroscopic_torque_B(vehicle.actuators.rotor_inertia, actual, rates, state.w_WB_B);
  }
  add(wrench, rotor_drag(vehicle, state, v_wind_W));
  StateDot d = rigid_body_derivative_in_wind(vehicle, state, wrench, v_wind_W);
  d.rotor_speeds_dot = rates.rotor_accelerations;
  d.tilts_dot = rates.tilt_rates;
  return d;
}

// The paper form takes thrust Kf w^2 and moment Km w^2 from the speeds: the speeds sqrt(e_i) w_i
// give e_i Kf w_i^2 (to rounding; exact for e = 0, 1/4, 1); the gyroscopic torque and the rotor
// drag keep the actual speeds.
StateDot paper_air_stage(const Vehicle& vehicle, const State& state, const ActuatorDrive& drive,
                         const StepDerivative::HeldStep& held, const Eigen::Vector3d& v_wind_W) {
  const ActuatorValues& actual = state.actuators;
  const ActuatorRates rates = actuator_rates(vehicle.actuators, actual, drive);
  Eigen::Vector3d tau_extra = Eigen::Vector3d::Zero();
  if (vehicle.actuators.rotor_inertia > 0.0) {
    tau_extra =
        rotor_gyroscopic_torque_B(vehicle.actuators.rotor_inertia, actual, rates, state.w_WB_B);
  }
  const Wrench h = rotor_drag(vehicle, state, v_wind_W);
  tau_extra += h.tau_B;
  const Eigen::Vector3d f_extra_W = state.q_WB * h.f_B;
  ActuatorValues thrusting = actual;
  thrusting.rotor_speeds = held.effectiveness.cwiseSqrt().cwiseProduct(actual.rotor_speeds);
  StateDot d = paper_derivative_in_wind(vehicle, state, thrusting, tau_extra, f_extra_W, v_wind_W);
  d.rotor_speeds_dot = rates.rotor_accelerations;
  d.tilts_dot = rates.tilt_rates;
  return d;
}

StateDot held_wrench_air_stage(const Vehicle& vehicle, const State& state,
                               const ActuatorDrive& /*drive*/, const StepDerivative::HeldStep& held,
                               const Eigen::Vector3d& v_wind_W) {
  if (!(vehicle.rotor_drag_coefficient > 0.0)) {
    return rigid_body_derivative_in_wind(vehicle, state, held.rotors, v_wind_W);
  }
  Wrench wrench = held.rotors;
  const Eigen::Vector3d v_air_B = state.q_WB.conjugate() * (state.v_WB - v_wind_W);
  add(wrench, rotor_drag_wrench_B(vehicle, state.actuators, held.axes, v_air_B, state.w_WB_B));
  return rigid_body_derivative_in_wind(vehicle, state, wrench, v_wind_W);
}

using StageFn = StateDot (*)(const Vehicle&, const State&, const ActuatorDrive&,
                             const StepDerivative::HeldStep&, const Eigen::Vector3d&);

StageFn whole_stage(DynamicsModel model, bool air) {
  if (model == DynamicsModel::kPaper) return air ? &paper_air_stage : &paper_stage;
  return air ? &rigid_body_air_stage : &rigid_body_stage;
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

StepDerivative::StepDerivative(const Vehicle& vehicle, DynamicsModel model, bool ground, bool wind)
    : vehicle_(vehicle),
      air_(wind || vehicle.rotor_drag_coefficient > 0.0),
      whole_(whole_stage(model, air_)),
      wrench_held_(model == DynamicsModel::kRigidBody && rotor_wrench_held_over_step(vehicle)),
      stage_(wrench_held_ ? (air_ ? &held_wrench_air_stage : &held_wrench_stage) : whole_),
      ground_(ground),
      axes_held_(wrench_held_ && vehicle.rotor_drag_coefficient > 0.0),
      model_(model) {}

void StepDerivative::set_rotor_effectiveness(const RotorVector& effectiveness) {
  held_.effectiveness = effectiveness;
  faulty_ = true;
  // The held wrench (begin_step) is computed with the effectiveness; every other stage, and the
  // ground contact's derivative at rest, becomes the general one, which applies it.
  air_ = true;
  whole_ = whole_stage(model_, true);
  if (!wrench_held_) stage_ = whole_;
}

void StepDerivative::ground_contact(const State& start, State& next) const {
  if (!ground_ || !in_ground_contact(next)) return;
  // docs/model.md, "Ground": resting or lifting, by the vertical acceleration at rest there.
  const double a_z =
      whole_(vehicle_, resting_on_ground(start, next), *drive_, held_, v_wind_W_).v_dot.z();
  next = tiltsim::ground_contact(start, next, a_z);
}

}  // namespace tiltsim
