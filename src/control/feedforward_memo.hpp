// Memos for the parts of a control step that depend only on the reference attitude, which the
// scenario holds constant between its schedule entries: the theorem hover operating point
// (operating_point.hpp) and the controller's feedforward (paper_controller.hpp). Each keeps its
// last inputs and result and recomputes only when an input changes bitwise (so -0 and +0, which
// trigonometry tells apart, count as different), which makes every value exactly that of a fresh
// call. docs/performance.md, "What was optimised".
#pragma once

#include "tiltsim/control/paper_controller.hpp"
#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// theorem_hover(vehicle, attitude), remembered for the last attitude. `vehicle` must be the same
// object at every call.
class TheoremHoverMemo {
 public:
  const ActuatorValues& get(const Vehicle& vehicle, const EulerAngles& attitude);

 private:
  bool valid_ = false;
  EulerAngles attitude_;  // [rad] the input of hover_
  ActuatorValues hover_;  // [rad/s], [rad]
};

// controller_feedforward(vehicle, reference, hover), remembered for the last reference attitude,
// attitude rate and operating point (the only parts of its inputs it reads). `vehicle` must be the
// same object at every call.
class FeedforwardMemo {
 public:
  const ControllerFeedforward& get(const Vehicle& vehicle, const ReferenceSample& reference,
                                   const ActuatorValues& hover);

 private:
  bool valid_ = false;
  EulerAngles attitude_;       // [rad] the inputs of feedforward_
  EulerAngles attitude_rate_;  // [rad/s]
  ActuatorValues hover_;       // [rad/s], [rad]
  ControllerFeedforward feedforward_;
};

}  // namespace tiltsim
