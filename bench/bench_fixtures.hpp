// Shared inputs of the benchmarks: the paper scenario as loaded from its YAML, a sink that keeps
// nothing, a representative flight state, and the CSV rows of the paper mission.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "tiltsim/core/state.hpp"
#include "tiltsim/sim/scenario.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim::bench {

// Path of a file in the source tree (the benchmarks run from any directory).
std::string source_path(const std::string& relative);

// scenarios/paper_pitch18.yaml, loaded once.
const Scenario& paper_scenario();

// Keeps nothing: the step loop is timed without output.
class NullSink : public SampleSink {
 public:
  void write(const Sample& /*sample*/) override {}
};

// A state of the paper mission in the pitch ramp (t = 3.5 s), where every stage does real work:
// position and attitude errors, a moving attitude reference, tilted rotors.
struct FlightPoint {
  double t = 0.0;  // [s]
  State state;
  ActuatorValues applied;  // what the controller applied at `state`
};
const FlightPoint& ramp_flight_point();

// Every output row of the paper mission (27 columns: pinned + reference), in run order, read back
// from the CSV the real sink writes, so the benchmarks format the numbers a user gets.
constexpr std::size_t kPinnedColumns = 21;
constexpr std::size_t kAllColumns = 27;
using CsvRow = std::array<double, kAllColumns>;
const std::vector<CsvRow>& paper_rows();

}  // namespace tiltsim::bench
