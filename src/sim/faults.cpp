#include "tiltsim/sim/faults.hpp"

#include <algorithm>
#include <cmath>

namespace tiltsim {

long fault_step(const TimeGrid& grid, double t) {
  constexpr double kStepTolerance = 1e-9;  // [steps] time rounding of t = k dt
  return std::max(0L, static_cast<long>(std::ceil(t / grid.dt() - kStepTolerance)));
}

FaultSchedule::FaultSchedule(const std::vector<Fault>& faults, const TimeGrid& grid)
    : faults_(faults) {
  std::stable_sort(faults_.begin(), faults_.end(),
                   [](const Fault& a, const Fault& b) { return a.t < b.t; });
  for (const Fault& f : faults_) due_.push_back(fault_step(grid, f.t));
}

void FaultSchedule::activate(long k, const ActuatorValues& actual, StepDerivative& dynamics) {
  bool rotor_changed = false;
  for (; next_ < due_.size() && due_[next_] <= k; ++next_) {
    const Fault& f = faults_[next_];
    if (f.kind == FaultKind::kRotor) {
      // A second fault on the same rotor replaces the first's effectiveness.
      effectiveness_[f.index] = f.effectiveness;
      rotor_changed = true;
      ++rotor_faults_active_;
    } else if (!stuck_[f.index]) {
      stuck_[f.index] = true;
      frozen_tilts_[f.index] = actual.tilts[f.index];
      any_stuck_ = true;
    }
  }
  if (rotor_changed) dynamics.set_rotor_effectiveness(effectiveness_);
}

}  // namespace tiltsim
