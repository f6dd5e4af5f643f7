// The simulation loop. Each step runs, in this fixed order: reference -> hover operating point ->
// controller (or open-loop schedule) -> actuators -> dynamics -> integrator. All wiring between
// the stages is in simulate(); the stages themselves are pure functions.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/sim/metrics.hpp"
#include "tiltsim/control/reference.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/scenario.hpp"
#include "tiltsim/core/state.hpp"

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
};

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void write(const Sample& sample) = 0;
};

struct RunResult {
  long steps_completed = 0;  // integration steps taken
  double t_end = 0.0;        // [s] time of the last finite state
  std::optional<RunFailure> failure;
  RunMetrics metrics;        // over every step (metrics.hpp); no settling time if the run failed
};

// Called every kProgressInterval steps with the current time and the run's duration [s]; the
// caller decides whether and how to show it (the library never prints).
using ProgressFn = std::function<void(double t, double duration)>;
constexpr long kProgressInterval = 1000;  // [steps]

RunResult simulate(const Scenario& scenario, SampleSink& sink, const ProgressFn& progress = {});

}  // namespace tiltsim
