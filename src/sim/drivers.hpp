// What drives a run, chosen once by simulate() from Scenario::control: the paper's controller or
// the full-pose controller in closed loop, or a schedule of actuator commands in open loop. Each
// driver's command(t, state) runs the stages ahead of the actuators for one step and returns what
// the rest of the step needs:
//   closed loop, law paper:     reference -> operating point (theorem hover, or the trim
//                               schedule) -> controller
//   closed loop, law full_pose: reference -> attitude target -> controller -> wrench allocation
//   open loop:                  the schedule entry in force at t
// `kAllocates` says whether the driver's command comes from the wrench allocation, whose
// saturation the metrics then time.
#pragma once

#include <memory>
#include <optional>
#include <utility>

#include "control/feedforward_memo.hpp"
#include "tiltsim/control/full_pose_controller.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/model/wrench_allocation.hpp"
#include "tiltsim/sim/faults.hpp"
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
  bool allocation_saturated = false;  // full pose: the allocation could not give the wrench
  const State* measured = nullptr;    // what the controller saw (FeedbackDriver); null: the state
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
    return {control.command, control.attitude, &reference_, false};
  }

  // The reference at t, for a step at which the controller does not run (FeedbackDriver).
  const ReferenceSample* reference_at(double t) {
    reference_ = loop_.reference.at(t);
    return &reference_;
  }

  std::optional<SettlingSpec> settling() const { return settling_spec(loop_.reference); }
  static constexpr bool kAllocates = false;

 private:
  const Vehicle& vehicle_;
  const ClosedLoop& loop_;
  std::shared_ptr<const TrimSchedule> trim_;  // hover: trim; null for hover: theorem
  ReferenceSample reference_;                 // the last step's, which its DriverOutput points to
  TheoremHoverMemo theorem_hover_memo_;
  FeedforwardMemo feedforward_memo_;
};

// controller.law: full_pose (full_pose_controller.hpp). The allocator (the effectiveness matrix of
// the geometry and its factorisation) is built once; the attitude target changes only with the
// schedule's attitude and rate, so it is recomputed only when they change (held attitudes: once).
// With controller.fault_aware (`faults` non-null), the allocator is rebuilt with the rotors'
// effectiveness at the first step of each rotor fault (docs/faults.md).
class FullPoseDriver {
 public:
  FullPoseDriver(const Vehicle& vehicle, const ClosedLoop& loop,
                 const FaultSchedule* faults = nullptr)
      : vehicle_(vehicle), loop_(loop), allocator_(vehicle), faults_(faults) {}

  DriverOutput command(double t, const State& state) {
    if (faults_ != nullptr && faults_->rotor_faults_active() != rotor_faults_known_) {
      allocator_ = WrenchAllocator(vehicle_, faults_->rotor_effectiveness());
      rotor_faults_known_ = faults_->rotor_faults_active();
    }
    reference_ = loop_.reference.at(t);
    if (!target_valid_ || !same(reference_.attitude, target_attitude_) ||
        !same(reference_.attitude_rate, target_rate_)) {
      target_ = attitude_target(reference_.attitude, reference_.attitude_rate);
      target_attitude_ = reference_.attitude;
      target_rate_ = reference_.attitude_rate;
      target_valid_ = true;
    }
    const FullPoseOutput control = full_pose_controller(
        vehicle_, loop_.full_pose_gains, allocator_, reference_, target_, previous_tilts_, state);
    previous_tilts_ = control.command.tilts;
    return {control.command, control.attitude, &reference_, control.saturated};
  }

  // The reference at t, for a step at which the controller does not run (FeedbackDriver).
  const ReferenceSample* reference_at(double t) {
    reference_ = loop_.reference.at(t);
    return &reference_;
  }

  std::optional<SettlingSpec> settling() const { return settling_spec(loop_.reference); }
  static constexpr bool kAllocates = true;

 private:
  static bool same(const EulerAngles& a, const EulerAngles& b) {
    return a.roll == b.roll && a.pitch == b.pitch && a.yaw == b.yaw;
  }

  const Vehicle& vehicle_;
  const ClosedLoop& loop_;
  WrenchAllocator allocator_;
  const FaultSchedule* faults_;  // fault_aware: the run's; null: the controller does not know
  long rotor_faults_known_ = 0;  // the rotor faults allocator_ includes
  ReferenceSample reference_;    // the last step's, which its DriverOutput points to
  AttitudeTarget target_;        // of target_attitude_ and target_rate_
  EulerAngles target_attitude_;
  EulerAngles target_rate_;
  bool target_valid_ = false;
  RotorVector previous_tilts_ = RotorVector::Zero();  // [rad] the last command's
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
      held_saturated_ = controlled.allocation_saturated;
      reference = controlled.reference;
    } else {
      reference = inner_.reference_at(t);
    }
    return {held_, euler_from_quaternion(state.q_WB), reference, held_saturated_,
            &feedback_.measured()};
  }

  std::optional<SettlingSpec> settling() const { return inner_.settling(); }
  static constexpr bool kAllocates = Inner::kAllocates;

 private:
  Inner inner_;
  Feedback feedback_;
  ActuatorValues held_;          // the controller's last command
  bool held_saturated_ = false;  // ... and whether its allocation saturated
};

class OpenLoopDriver {
 public:
  explicit OpenLoopDriver(const OpenLoop& loop) : loop_(loop) {}

  DriverOutput command(double t, const State& /*state*/) const {
    return {loop_.at(t), {}, nullptr, false};
  }

  std::optional<SettlingSpec> settling() const { return std::nullopt; }
  static constexpr bool kAllocates = false;

 private:
  const OpenLoop& loop_;
};

}  // namespace tiltsim
