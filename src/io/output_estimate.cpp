#include "tiltsim/io/output_estimate.hpp"

#include <variant>

#include "tiltsim/io/timeseries.hpp"
#include "tiltsim/sim/time_grid.hpp"

namespace tiltsim {

RunSize estimate_run_size(const Scenario& scenario) {
  RunSize size;
  size.steps = TimeGrid::steps_for(scenario.sim.dt, scenario.sim.duration);
  const long every = scenario.output.every;
  // Rows at k = 0, every, 2 every, ... <= steps, plus the last step when it is not among them.
  size.rows = size.steps / every + 1 + (size.steps % every != 0 ? 1 : 0);
  const auto columns = timeseries_columns(std::holds_alternative<ClosedLoop>(scenario.control),
                                          false, scenario.wind.enabled, scenario.output.measured);
  double header = 0.0;
  for (const auto& c : columns) header += static_cast<double>(c.size() + 1);
  size.bytes = header + static_cast<double>(size.rows) * static_cast<double>(columns.size()) *
                            kBytesPerValue;
  return size;
}

}  // namespace tiltsim
