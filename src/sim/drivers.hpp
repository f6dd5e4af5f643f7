// What drives a run, chosen once by simulate() from Scenario::control: the paper's controller in
// closed loop, or a schedule of actuator commands in open loop. Each driver's command(t, state)
// runs the stages ahead of the actuators for one step and returns what the rest of the step needs:
//   closed loop: reference -> operating point (theorem hover, or the trim schedule) -> controller
//   open loop:   the schedule entry in force at t
#pragma once

#include <memory>
#include <optional>
#include <utility>

#include "control/feedforward_memo.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/sim/feedback.hpp"
#include "tiltsim/sim/metrics.hpp"
#include "tiltsim/sim/scenario.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

namespace tiltsim {

// One step's command and what the metrics and the output report with it.
struct DriverOutput {
  ActuatorValues command;  // [rad/s], [rad] asked for over [t, t + dt), before limits and lags
  EulerAngles attitude;    // [rad] of state.q_WB as the controller measured it ({} open loop)
  const ReferenceSample* reference = nullptr;  // the reference at t; null in open loop
  const State* measured = nullptr;  // what the controller saw (FeedbackDriver); null: the state
};

class ClosedLoopDriver {
 public:
  // hover: trim gets the trims along the attitude schedule before the loop (trim_schedule.hpp).
  ClosedLoopDriver(const Vehicle& vehicle, const ClosedLoop& loop)
      : vehicle_(vehicle),
        loop_(loop),
        trim_(loop.hover == HoverMode::kTrim
                  ? shared_trim_schedule(vehicle, loop.reference.attitude(), trim_limits(vehicle))
                  : nullptr) {}

  DriverOutput command(double t, const State& state) {
    reference_ = loop_.reference.at(t);
    // The hover and the feedforward change only with the reference attitude (feedforward_memo.hpp).
    const ActuatorValues hover =
        trim_ ? trim_->at(t) : theorem_hover_memo_.get(vehicle_, reference_.attitude);
    const ControlOutput control =
        paper_controller(vehicle_, loop_.gains, reference_, hover,
                         feedforward_memo_.get(vehicle_, reference_, hover), state);
    return {control.command, control.attitude, &reference_};
  }

  // The reference at t, for a step at which the controller does not run (FeedbackDriver).
  const ReferenceSample* reference_at(double t) {
    reference_ = loop_.reference.at(t);
    return &reference_;
  }

  std::optional<SettlingSpec> settling() const { return settling_spec(loop_.reference); }

 private:
  const Vehicle& vehicle_;
  const ClosedLoop& loop_;
  std::shared_ptr<const TrimSchedule> trim_;  // hover: trim; null for hover: theorem
  ReferenceSample reference_;                 // the last step's, which its DriverOutput points to
  TheoremHoverMemo theorem_hover_memo_;
  FeedforwardMemo feedforward_memo_;
};

// A closed-loop driver behind the feedback stage (feedback.hpp): the controller runs every N-th
// step on the delayed, noisy sample and its command is held in between; the metrics and the output
// get the true attitude and the reference at every step. Chosen once by simulate() when the
// scenario has `feedback:`.
template <class Inner>
class FeedbackDriver {
 public:
  FeedbackDriver(Inner inner, Feedback feedback)
      : inner_(std::move(inner)), feedback_(std::move(feedback)) {}

  DriverOutput command(double t, const State& state) {
    feedback_.push(state);
    const ReferenceSample* reference = nullptr;
    if (feedback_.controller_runs()) {
      const DriverOutput controlled = inner_.command(t, feedback_.measure());
      held_ = controlled.command;
      reference = controlled.reference;
    } else {
      reference = inner_.reference_at(t);
    }
    return {held_, euler_from_quaternion(state.q_WB), reference, &feedback_.measured()};
  }

  std::optional<SettlingSpec> settling() const { return inner_.settling(); }

 private:
  Inner inner_;
  Feedback feedback_;
  ActuatorValues held_;  // the controller's last command
};

class OpenLoopDriver {
 public:
  explicit OpenLoopDriver(const OpenLoop& loop) : loop_(loop) {}

  DriverOutput command(double t, const State& /*state*/) const {
    return {loop_.at(t), {}, nullptr};
  }

  std::optional<SettlingSpec> settling() const { return std::nullopt; }

 private:
  const OpenLoop& loop_;
};

}  // namespace tiltsim
