#include "tiltsim/sim/simulation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/core/error.hpp"
#include "control/feedforward_memo.hpp"
#include "tiltsim/model/ground.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/sim/integrators.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/sim/time_grid.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

namespace tiltsim {

RunResult simulate(const Scenario& scenario, SampleSink& sink, const ProgressFn& progress) {
  const Vehicle& vehicle = scenario.vehicle;
  const long steps = TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration);
  if (steps < 1 || scenario.output.every < 1) {
    // The loader rejects these; a hand-built Scenario must too (the loop would not end).
    throw InputError(fmt::format("sim: duration {} is not a whole number of steps of dt {} (or "
                                 "output.every {} < 1)",
                                 scenario.sim.duration, scenario.sim.dt, scenario.output.every));
  }
  const TimeGrid grid(scenario.sim.dt, steps);
  const ClosedLoop* closed_loop = std::get_if<ClosedLoop>(&scenario.control);
  const OpenLoop* open_loop = std::get_if<OpenLoop>(&scenario.control);
  const long every = scenario.output.every;
  const ActuatorParams& actuators = vehicle.actuators;
  const VehicleDerivativeFn derivative = vehicle_derivative_for(scenario.sim.model);
  // Ideal actuators and no rotor inertia: the rotors' wrench is computed once per step for all
  // the integrator's stages (vehicle_model.hpp), the same bits as the whole derivative at each stage.
  const bool wrench_held =
      scenario.sim.model == DynamicsModel::kRigidBody && rotor_wrench_held_over_step(vehicle);

  // hover: trim — the exact trims along the attitude schedule, before the loop (trim_schedule.hpp).
  std::shared_ptr<const TrimSchedule> trim;
  if (closed_loop != nullptr && closed_loop->hover == HoverMode::kTrim) {
    trim = shared_trim_schedule(vehicle, closed_loop->reference.attitude(), trim_limits(vehicle));
  }
  const AbortCheck abort_check(scenario.sim.abort);

  RunResult result;
  MetricsAccumulator metrics(grid.dt(), rotor_speed_limits(vehicle),
                             closed_loop != nullptr
                                 ? std::optional<SettlingSpec>(settling_spec(closed_loop->reference))
                                 : std::nullopt);
  State state = scenario.initial;
  ReferenceSample reference;
  TheoremHoverMemo theorem_hover_memo;  // the hover and the feedforward change only with the
  FeedforwardMemo feedforward_memo;     // reference attitude (feedforward_memo.hpp)
  for (long k = 0;; ++k) {
    const double t = grid.time(k);

    // reference -> hover operating point -> controller (or open-loop schedule)
    ActuatorValues command;
    EulerAngles attitude;  // [rad] of state.q_WB, converted once by the controller
    if (closed_loop != nullptr) {
      reference = closed_loop->reference.at(t);
      const ActuatorValues hover =
          trim ? trim->at(t) : theorem_hover_memo.get(vehicle, reference.attitude);
      const ControlOutput control =
          paper_controller(vehicle, closed_loop->gains, reference, hover,
                           feedforward_memo.get(vehicle, reference, hover), state);
      command = control.command;
      attitude = control.attitude;
    } else {
      command = open_loop->at(t);
    }
    // -> actuators: the command, clamped, is held over [t, t + dt); ideal channels take it now
    const ActuatorDrive drive = actuator_drive(actuators, command, state.actuators, grid.dt());
    state.actuators = actuators_at_step_start(actuators, state.actuators, drive);

    const bool last = k == grid.steps();
    if (closed_loop != nullptr) {
      metrics.add(t, state, attitude, command, state.actuators, &reference, !last);
    } else {
      metrics.add(t, state, command, state.actuators, nullptr, !last);
    }
    if (progress && k % kProgressInterval == 0) progress(t, scenario.sim.duration);
    if (k % every == 0 || last) {
      sink.write({t, &state, &state.actuators, closed_loop != nullptr ? &reference : nullptr, &command});
    }
    result.t_end = t;
    if (last) break;
    metrics.add_saturation(drive.saturated);

    // -> dynamics -> integrator (the drive held over [t, t + dt))
    State next;
    if (wrench_held) {
      const Wrench rotors =
          rotor_wrench_B(vehicle, state.actuators.rotor_speeds, state.actuators.tilts);
      next = step(scenario.sim.integrator, state, grid.dt(), [&](const State& s) {
        return rigid_body_derivative(vehicle, s, rotors);
      });
    } else {
      next = step(scenario.sim.integrator, state, grid.dt(), [&](const State& s) {
        return derivative(vehicle, s, drive);
      });
    }
    settle_actuators(actuators, drive, next.actuators);
    // -> ground contact, only for a step that ends in the ground (ground.hpp)
    if (scenario.sim.ground && in_ground_contact(next)) {
      const double a_z = derivative(vehicle, resting_on_ground(state, next), drive).v_dot.z();
      next = ground_contact(state, next, a_z);
    }
    if (auto failure = abort_check.check(next, grid.time(k + 1))) {
      result.failure = std::move(failure);
      break;
    }
    state = next;
    result.steps_completed = k + 1;
  }
  result.metrics = metrics.finish();
  if (result.failure) result.metrics.settling_time.reset();
  return result;
}

}  // namespace tiltsim
