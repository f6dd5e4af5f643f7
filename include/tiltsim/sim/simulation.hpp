// The simulation loop, a fixed-order executive. What varies between runs is chosen once, before
// the first step: the driver (closed loop by the paper's controller, or open loop by a schedule;
// src/sim/drivers.hpp) and the vehicle model's step derivative (StepDerivative,
// vehicle_model.hpp). Each step from t then runs, in this order:
//   reference -> operating point -> controller (or the open-loop schedule) -> actuators ->
//   row check (the command and actual values finite, the tilts in the model's domain) ->
//   output of the sample at t (the state, and the command and actual values acting over
//   [t, t + dt)) -> dynamics -> integrator -> ground contact (and its impact speed) ->
//   divergence check.
// All wiring between the stages is in simulate(); the stages themselves are pure functions.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/metrics.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

// One output sample, at t = k dt. `applied` is what acts over [t, t + dt): the actual rotor
// speeds and tilts at t (with a lag they move on during the step); `command` is what the
// controller or schedule asked for (before limits and lags).
struct Sample {
  double t = 0.0;  // [s]
  const State* state = nullptr;
  const ActuatorValues* applied = nullptr;
  const ReferenceSample* reference = nullptr;  // null in open loop
  const ActuatorValues* command = nullptr;
  const Eigen::Vector3d* wind_W = nullptr;  // [m/s] the wind over [t, t + dt); null without wind
  const State* measured = nullptr;  // the controller's sample (feedback.hpp); null: the state
};

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void write(const Sample& sample) = 0;
};

struct RunResult {
  long steps_completed = 0;            // integration steps taken
  double t_end = 0.0;                  // [s] time of the last finite state
  std::optional<double> t_last_row;    // [s] time of the last row written; empty: none
  std::optional<double> impact_speed;  // [m/s] largest -vz at a ground contact; empty: none
  std::optional<RunFailure> failure;
  RunMetrics metrics;           // over every step (metrics.hpp); no settling time if the run failed
  double max_wind_speed = 0.0;  // [m/s] largest |v_wind_W| over the steps; 0 without wind
};

// Called every kProgressInterval steps with the current time and the run's duration [s]; the
// caller decides whether and how to show it (the library never prints).
using ProgressFn = std::function<void(double t, double duration)>;
constexpr long kProgressInterval = 1000;  // [steps]

RunResult simulate(const Scenario& scenario, SampleSink& sink, const ProgressFn& progress = {});

}  // namespace tiltsim
