// The vehicle model of a run: actuator dynamics -> rotor wrench and gyroscopic torques -> the
// selected equations of motion (sim.model: rigid_body | paper) -> ground contact. Chosen once per
// run (StepDerivative); the per-rotor work is inline in each model.
#pragma once

#include <optional>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/rotor_drag.hpp"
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

// What the simulation loop integrates: the vehicle's derivative over one step, with everything
// that depends on the model (sim.model), the actuators and sim.ground chosen once per run. Per
// step the loop calls begin_step(), hands the object to the integrator as f(state), then
// ground_contact():
//
//   derivative.begin_step(state, drive);
//   State next = step(integrator, state, dt, derivative);
//   derivative.ground_contact(state, next);
//
// Rigid body with the rotors' wrench held over the step (ideal actuators without a slew limit and
// no rotor inertia: no stage moves the rotors or couples the body rates into their torque): the
// wrench is computed once per step by begin_step() and each stage runs only the rigid body, the
// same bits as the whole derivative at every stage. Otherwise each stage runs the whole
// derivative of vehicle_derivative_for(model).
//
// In wind (`wind` true) or with rotor drag (Vehicle::rotor_drag_coefficient > 0) the stages are
// the same models with the drag on the air-relative velocity, v_WB - v_wind_W (docs/model.md
// Eq. (W2)), plus the rotors' H-force (rotor_drag.hpp); the loop sets the step's wind with
// set_wind() before begin_step(). Without either, the still-air stages above run unchanged.
class StepDerivative {
 public:
  StepDerivative(const Vehicle& vehicle, DynamicsModel model, bool ground, bool wind = false);

  // The wind over the coming step [m/s], world frame (held over the step).
  void set_wind(const Eigen::Vector3d& v_wind_W) { v_wind_W_ = v_wind_W; }

  // Starts a step from `start` whose actuators follow `drive` (which must outlive the step).
  void begin_step(const State& start, const ActuatorDrive& drive) {
    drive_ = &drive;
    if (wrench_held_ && axes_held_) {
      // With rotor drag: the axes once, for the wrench and the stages' H-forces.
      held_.axes = thrust_axes_B(start.actuators.tilts);
      held_.rotors =
          rotor_wrench_B(vehicle_, start.actuators.rotor_speeds, held_.axes, held_.effectiveness);
    } else if (wrench_held_) {
      held_.rotors =
          faulty_ ? rotor_wrench_B(vehicle_, start.actuators.rotor_speeds, start.actuators.tilts,
                                   held_.effectiveness)
                  : rotor_wrench_B(vehicle_, start.actuators.rotor_speeds, start.actuators.tilts);
    }
  }

  // The derivative at `state`, a stage of the step begun last.
  StateDot operator()(const State& state) const {
    return stage_(vehicle_, state, *drive_, held_, v_wind_W_);
  }

  // From the next step on, rotor i makes only the fraction effectiveness[i] in [0, 1] of its
  // thrust and reaction torque (a rotor fault, docs/faults.md Eq. (X1)); its speed and gyroscopic
  // torque are unchanged. A run without a rotor fault never calls this and keeps the plain path;
  // after it every stage is the general one (the air stages, which take the effectiveness; in
  // still air their wind is zero, the same bits as the still-air derivative).
  void set_rotor_effectiveness(const RotorVector& effectiveness);
  const RotorVector& rotor_effectiveness() const { return held_.effectiveness; }

  // With sim.ground, a step from `start` that ends in the ground (ground.hpp) gets the contact:
  // `next` is changed in place, using the whole derivative at rest on the ground. Otherwise, and
  // for a step that ends above the ground, `next` is left as it is.
  void ground_contact(const State& start, State& next) const;

 public:
  // What a step holds when the actuators are held over it (wrench_held_).
  struct HeldStep {
    Wrench rotors;                                    // the rotors' wrench, Eq. (M7)
    RotorAxes axes;                                   // their thrust axes (with rotor drag)
    RotorVector effectiveness = RotorVector::Ones();  // [-] rotor faults; the air stages use it
  };

 private:
  // The derivative at a stage: the model's whole one, or the rigid body with `held` as the wrench;
  // the air stages use `v_wind_W`, the still-air ones ignore it.
  using StageFn = StateDot (*)(const Vehicle& vehicle, const State& state,
                               const ActuatorDrive& drive, const HeldStep& held,
                               const Eigen::Vector3d& v_wind_W);

  const Vehicle& vehicle_;
  bool air_;          // in wind or with rotor drag: the air stages
  StageFn whole_;     // the model's whole derivative (air or still-air)
  bool wrench_held_;  // the rigid body with the rotors' wrench held over the step
  StageFn stage_;     // chosen by the constructor from the model and wrench_held_
  bool ground_;       // sim.ground
  const ActuatorDrive* drive_ = nullptr;  // the current step's
  bool axes_held_ = false;                // wrench_held_ with rotor drag: the thrust axes too
  HeldStep held_;                         // the current step's, when wrench_held_
  Eigen::Vector3d v_wind_W_ = Eigen::Vector3d::Zero();  // [m/s] the current step's
  DynamicsModel model_;
  bool faulty_ = false;  // set_rotor_effectiveness was called: the general (air) stages
};

}  // namespace tiltsim
