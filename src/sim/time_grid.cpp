#include "tiltsim/sim/time_grid.hpp"

#include <cmath>

namespace tiltsim {

TimeGrid::TimeGrid(double dt, long steps) : dt_(dt), steps_(steps) {
  const double n = std::round(1.0 / dt);
  if (n >= 1.0 && n < 1e15 && 1.0 / n == dt) rate_ = n;
}

TimeGrid::TimeGrid(double dt, long steps, double end) : TimeGrid(dt, steps) {
  has_end_ = true;
  end_ = end;
}

long TimeGrid::steps_for(double dt, double duration) {
  const double ratio = duration / dt;
  const double n = std::round(ratio);
  if (!(n >= 1.0) || n > kMaxSteps || std::abs(ratio - n) > 1e-9 * n) return -1;
  return static_cast<long>(n);
}

}  // namespace tiltsim
