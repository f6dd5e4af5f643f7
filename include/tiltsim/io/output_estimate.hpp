// How big a run's CSV will be, estimated before it starts, so that a run that would fill a disk
// can be warned about (the CLI warns above kLargeOutputBytes).
#pragma once

#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

constexpr double kLargeOutputBytes = 1e9;  // [bytes] about 1 GB
// [bytes] per CSV value with its separator: shortest round-trip doubles, measured 15.5 on
// scenarios/paper_pitch18.yaml (5019582 bytes / 12001 rows / 27 columns).
constexpr double kBytesPerValue = 16.0;

struct RunSize {
  long steps = 0;      // integration steps
  long rows = 0;       // CSV data rows (every `output.every` steps, and the last)
  double bytes = 0.0;  // [bytes] estimated CSV size, header included
};

RunSize estimate_run_size(const Scenario& scenario);

}  // namespace tiltsim
