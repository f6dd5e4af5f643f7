#include "tiltsim/sim/simulation.hpp"

#include <fmt/format.h>

#include "sim/drivers.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/faults.hpp"
#include "tiltsim/sim/feedback.hpp"
#include "tiltsim/sim/integrators.hpp"
#include "tiltsim/sim/metrics.hpp"
#include "tiltsim/sim/time_grid.hpp"

namespace tiltsim {
namespace {

TimeGrid time_grid(const Scenario& scenario) {
  const long steps = TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration);
  if (steps < 1 || scenario.output.every < 1) {
    // The loader rejects these; a hand-built Scenario must too (the loop would not end).
    throw InputError(
        fmt::format("sim: duration {} is not a whole number of steps of dt {} (or "
                    "output.every {} < 1)",
                    scenario.sim.duration, scenario.sim.dt, scenario.output.every));
  }
  return TimeGrid(scenario.sim.dt, steps);
}

// The executive: every stage of a step, in the order of simulation.hpp. `Driver` is a driver of
// drivers.hpp, chosen once by simulate(), so the loop has no branch on the control mode.
template <class Driver>
RunResult run(const Scenario& scenario, const TimeGrid& grid, Driver driver, FaultSchedule& faults,
              SampleSink& sink, const ProgressFn& progress) {
  const ActuatorParams& actuators = scenario.vehicle.actuators;
  StepDerivative dynamics(scenario.vehicle, scenario.sim.model, scenario.sim.ground);
  const AbortCheck abort_check(scenario.sim.abort);
  MetricsAccumulator metrics(grid.dt(), rotor_speed_limits(scenario.vehicle), driver.settling());
  metrics.track_allocation(Driver::kAllocates);
  const long every = scenario.output.every;
  RunResult result;
  State state = scenario.initial;
  for (long k = 0;; ++k) {
    const double t = grid.time(k);
    const bool last = k == grid.steps();
    // faults whose time has come (faults.hpp) -> reference -> operating point -> controller (or
    // the open-loop schedule)
    faults.begin_step(k, state.actuators, dynamics);
    const DriverOutput out = driver.command(t, state);
    // -> actuators: the command (a stuck servo's tilt where it froze), clamped, is held over
    // [t, t + dt); ideal channels take it now
    const ActuatorDrive drive =
        actuator_drive(actuators, faults.command(out.command), state.actuators, grid.dt());
    state.actuators = actuators_at_step_start(actuators, state.actuators, drive);
    // -> output of the sample at t (metrics over every step, a row every output.every)
    metrics.add(t, state, out.attitude, out.command, state.actuators, out.reference, !last);
    if (progress && k % kProgressInterval == 0) progress(t, scenario.sim.duration);
    if (k % every == 0 || last) {
      sink.write({t, &state, &state.actuators, out.reference, &out.command, out.measured});
    }
    result.t_end = t;
    if (last) break;
    metrics.add_saturation(drive.saturated);
    metrics.add_allocation_saturation(out.allocation_saturated);
    // -> dynamics -> integrator (the drive held over [t, t + dt)) -> ground contact
    dynamics.begin_step(state, drive);
    State next = step(scenario.sim.integrator, state, grid.dt(), dynamics);
    settle_actuators(actuators, drive, next.actuators);
    dynamics.ground_contact(state, next);
    // -> divergence check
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

// A closed-loop driver, behind the feedback stage when the scenario has `feedback:` (chosen once).
template <class Driver>
RunResult run_closed_loop(const Scenario& scenario, const TimeGrid& grid, Driver driver,
                          FaultSchedule& faults, SampleSink& sink, const ProgressFn& progress) {
  if (scenario.feedback) {
    Feedback feedback(*scenario.feedback, grid.dt(), scenario.seed, scenario.initial);
    return run(scenario, grid, FeedbackDriver<Driver>(std::move(driver), std::move(feedback)),
               faults, sink, progress);
  }
  return run(scenario, grid, std::move(driver), faults, sink, progress);
}

}  // namespace

RunResult simulate(const Scenario& scenario, SampleSink& sink, const ProgressFn& progress) {
  const TimeGrid grid = time_grid(scenario);
  FaultSchedule faults(scenario.faults, grid);  // the run's (faults.hpp), which fault_aware reads
  if (const auto* loop = std::get_if<ClosedLoop>(&scenario.control)) {
    if (loop->law == ControlLaw::kFullPose) {
      return run_closed_loop(
          scenario, grid,
          FullPoseDriver(scenario.vehicle, *loop, loop->fault_aware ? &faults : nullptr), faults,
          sink, progress);
    }
    return run_closed_loop(scenario, grid, ClosedLoopDriver(scenario.vehicle, *loop), faults, sink,
                           progress);
  }
  return run(scenario, grid, OpenLoopDriver(std::get<OpenLoop>(scenario.control)), faults, sink,
             progress);
}

}  // namespace tiltsim
