#include "tiltsim/sim/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "sim/drivers.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/model/ground.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/model/wind.hpp"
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
  return TimeGrid(scenario.sim.dt, steps, scenario.sim.duration);  // the last row at the duration
}

// The executive: every stage of a step, in the order of simulation.hpp. `Driver` is a driver of
// drivers.hpp, chosen once by simulate(), so the loop has no branch on the control mode; so is
// kWind (environment.wind): the wind of a step is sampled at its start t and held over it
// (docs/model.md, "Wind and turbulence"), and without wind the loop is the still-air one.
template <bool kWind, class Driver>
RunResult run(const Scenario& scenario, const TimeGrid& grid, Driver driver, FaultSchedule& faults,
              SampleSink& sink, const ProgressFn& progress) {
  const ActuatorParams& actuators = scenario.vehicle.actuators;
  StepDerivative dynamics(scenario.vehicle, scenario.sim.model, scenario.sim.ground, kWind);
  std::optional<WindField> wind;
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();
  double max_wind_speed = 0.0;
  if constexpr (kWind) wind.emplace(scenario.wind, grid.dt(), scenario.seed);
  const AbortCheck abort_check(scenario.sim.abort);
  MetricsAccumulator metrics(grid.dt(), rotor_speed_limits(scenario.vehicle), driver.settling());
  metrics.track_allocation(Driver::kAllocates);
  const long every = scenario.output.every;
  const bool ground = scenario.sim.ground;
  RunResult result;
  State state = scenario.initial;
  for (long k = 0;; ++k) {
    const double t = grid.time(k);
    const bool last = k == grid.steps();
    if constexpr (kWind) {
      wind_W = wind->sample(t);  // -> the wind over [t, t + dt)
      max_wind_speed = std::max(max_wind_speed, wind_W.norm());
    }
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
    // -> the row's command and applied actuators: finite, tilts in the model's domain, else the
    // run stops before writing the row
    if (auto failure = abort_check.check_row(out.command, state.actuators, t)) {
      result.failure = std::move(failure);
      break;
    }
    if (progress && k % kProgressInterval == 0) progress(t, scenario.sim.duration);
    if (k % every == 0 || last) {
      sink.write({t, &state, &state.actuators, out.reference, &out.command,
                  kWind ? &wind_W : nullptr, out.measured});
      result.t_last_row = t;
    }
    result.t_end = t;
    if (last) break;
    metrics.add_saturation(drive.saturated);
    metrics.add_allocation_saturation(out.allocation_saturated);
    // -> dynamics -> integrator (the drive held over [t, t + dt)) -> ground contact
    if constexpr (kWind) dynamics.set_wind(wind_W);
    dynamics.begin_step(state, drive);
    State next = step(scenario.sim.integrator, state, grid.dt(), dynamics);
    settle_actuators(actuators, drive, next.actuators);
    const bool contact = ground && next.p_WB.z() <= 0.0 && in_ground_contact(next);
    const double vz = next.v_WB.z();  // [m/s] before the contact
    dynamics.ground_contact(state, next);
    // -> divergence check (the impact speed first: a crash also breaks other limits after it)
    if (contact) {
      const double impact_speed = std::max(0.0, -vz);  // [m/s]
      result.impact_speed = std::max(result.impact_speed.value_or(0.0), impact_speed);
      if (auto failure = abort_check.check_impact(impact_speed, grid.time(k + 1))) {
        result.failure = std::move(failure);
        break;
      }
    }
    if (auto failure = abort_check.check(next, grid.time(k + 1))) {
      result.failure = std::move(failure);
      break;
    }
    state = next;
    result.steps_completed = k + 1;
    if constexpr (kWind) wind->advance();
  }
  result.max_wind_speed = max_wind_speed;
  result.metrics = metrics.finish();
  if (result.failure) result.metrics.settling_time.reset();
  return result;
}

// A closed-loop driver, behind the feedback stage when the scenario has `feedback:` (chosen once).
template <bool kWind, class Driver>
RunResult run_closed_loop(const Scenario& scenario, const TimeGrid& grid, Driver driver,
                          FaultSchedule& faults, SampleSink& sink, const ProgressFn& progress) {
  if (scenario.feedback) {
    Feedback feedback(*scenario.feedback, grid.dt(), scenario.seed, scenario.initial);
    return run<kWind>(scenario, grid,
                      FeedbackDriver<Driver>(std::move(driver), std::move(feedback)), faults, sink,
                      progress);
  }
  return run<kWind>(scenario, grid, std::move(driver), faults, sink, progress);
}

template <bool kWind>
RunResult run_with(const Scenario& scenario, const TimeGrid& grid, SampleSink& sink,
                   const ProgressFn& progress) {
  FaultSchedule faults(scenario.faults, grid);  // the run's (faults.hpp), which fault_aware reads
  if (const auto* loop = std::get_if<ClosedLoop>(&scenario.control)) {
    if (loop->law == ControlLaw::kFullPose) {
      return run_closed_loop<kWind>(
          scenario, grid,
          FullPoseDriver(scenario.vehicle, *loop, loop->fault_aware ? &faults : nullptr), faults,
          sink, progress);
    }
    return run_closed_loop<kWind>(scenario, grid, ClosedLoopDriver(scenario.vehicle, *loop), faults,
                                  sink, progress);
  }
  return run<kWind>(scenario, grid, OpenLoopDriver(std::get<OpenLoop>(scenario.control)), faults,
                    sink, progress);
}

}  // namespace

RunResult simulate(const Scenario& scenario, SampleSink& sink, const ProgressFn& progress) {
  const TimeGrid grid = time_grid(scenario);
  if (scenario.wind.enabled) return run_with<true>(scenario, grid, sink, progress);
  return run_with<false>(scenario, grid, sink, progress);
}

}  // namespace tiltsim
