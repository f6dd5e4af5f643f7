// Actuator faults (docs/faults.md): from its time t, a rotor makes only the fraction e of its
// thrust and reaction torque (0: lost), or a servo freezes at the tilt it has at t. A fault
// changes nothing before its time. simulate() builds a FaultSchedule once per run; a run without
// faults keeps the plain model path (vehicle_model.hpp) and the controller's command unchanged.
#pragma once

#include <vector>

#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/sim/time_grid.hpp"

namespace tiltsim {

enum class FaultKind {
  kRotor,  // rotor `index` makes only `effectiveness` of its thrust and torque
  kServo,  // servo `index` stuck where it is
};

struct Fault {
  double t = 0.0;  // [s] from the first step at or after t
  FaultKind kind = FaultKind::kRotor;
  int index = 0;               // 0-based: rotor or servo i (1-based in the scenario) is i - 1
  double effectiveness = 1.0;  // [-] kRotor: the fraction of thrust and torque left, in [0, 1]
};

// The first step k with t_k >= t (t / dt rounded up, ignoring 1e-9 of a step, so that a fault at
// t = 6 with dt = 0.001 acts from k = 6000).
long fault_step(const TimeGrid& grid, double t);

class FaultSchedule {
 public:
  FaultSchedule(const std::vector<Fault>& faults, const TimeGrid& grid);

  // At the start of step k, before the controller: activates the faults whose step has come. A
  // rotor fault sets the effectiveness in `dynamics` (used from this step on); a servo fault
  // freezes servo i at actual.tilts[i].
  void begin_step(long k, const ActuatorValues& actual, StepDerivative& dynamics) {
    if (next_ < due_.size() && due_[next_] <= k) activate(k, actual, dynamics);
  }

  // The command the actuators follow: `asked` with each stuck servo's tilt replaced by where it
  // froze (its actual tilt then stays there: the drive has no error to follow).
  const ActuatorValues& command(const ActuatorValues& asked) {
    if (!any_stuck_) return asked;
    adjusted_ = asked;
    for (int i = 0; i < kNumRotors; ++i) {
      if (stuck_[i]) adjusted_.tilts[i] = frozen_tilts_[i];
    }
    return adjusted_;
  }

  // The rotors' effectiveness in force (ones before any rotor fault), and how many rotor faults
  // have acted so far (it changes exactly when the effectiveness may have).
  const RotorVector& rotor_effectiveness() const { return effectiveness_; }
  long rotor_faults_active() const { return rotor_faults_active_; }

 private:
  void activate(long k, const ActuatorValues& actual, StepDerivative& dynamics);

  std::vector<Fault> faults_;  // sorted by time (stable)
  std::vector<long> due_;      // fault_step of each
  std::size_t next_ = 0;
  RotorVector effectiveness_ = RotorVector::Ones();
  bool stuck_[kNumRotors] = {false, false, false, false};
  RotorVector frozen_tilts_ = RotorVector::Zero();  // [rad]
  bool any_stuck_ = false;
  long rotor_faults_active_ = 0;
  ActuatorValues adjusted_;
};

}  // namespace tiltsim
