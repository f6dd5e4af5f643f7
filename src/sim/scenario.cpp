#include "tiltsim/sim/scenario.hpp"

#include <algorithm>

namespace tiltsim {

ActuatorValues OpenLoop::at(double t) const {
  // The entry in force is the last one whose t <= `t` (the first starts at t = 0).
  const auto it = std::upper_bound(schedule.begin(), schedule.end(), t,
                                   [](double time, const OpenLoopKey& k) { return time < k.t; });
  return it == schedule.begin() ? schedule.front().command : std::prev(it)->command;
}

}  // namespace tiltsim
