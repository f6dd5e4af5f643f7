// The paper's PD controller (Sec. III): position PD Eq. (23), attitude from the commanded
// acceleration Eq. (24)-(25), attitude PD Eq. (20), collective from the vertical row of Eq. (8),
// mixing Eq. (19) and tilt commands Eq. (21)-(22), all in the convention of frames.hpp.
// A pure function: the caller supplies the hover operating point (operating_point.hpp).
#pragma once

#include "tiltsim/control/gains.hpp"
#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

struct ControlOutput {
  ActuatorValues command;    // rotor speeds [rad/s] and tilts [rad] to apply over [t, t+dt)
  EulerAngles attitude_des;  // [rad] phi^des, theta^des, psi^des of Eq. (25)
  EulerAngles attitude;      // [rad] the measured attitude the controller acted on (of state.q_WB)
};

// The part of the controller that depends only on the hover-attitude reference (and its rate)
// and the operating point `hover`, not on the state. It is unchanged while the reference attitude
// is held, so simulate() computes it once per distinct reference attitude.
struct ControllerFeedforward {
  double cos_yaw = 1.0;            // cos(psi_T), Eq. (24)
  double sin_yaw = 0.0;            // sin(psi_T), Eq. (24)
  double cos_pitch = 1.0;          // cos(theta_h^des), Eq. (24)
  Eigen::Vector3d w_des{0, 0, 0};  // [rad/s] body-rate reference p^des, q^des, r^des of Eq. (20)
  double vertical_gain = 0.0;      // [N/(rad/s)] collective gain, docs/model.md Eq. (M15)
};

ControllerFeedforward controller_feedforward(const Vehicle& vehicle,
                                             const ReferenceSample& reference,
                                             const ActuatorValues& hover);

// `hover` is the operating point for reference.attitude (theorem_hover() or a trim) and
// `feedforward` = controller_feedforward(vehicle, reference, hover).
ControlOutput paper_controller(const Vehicle& vehicle, const Gains& gains,
                               const ReferenceSample& reference, const ActuatorValues& hover,
                               const ControllerFeedforward& feedforward, const State& state);

// The same, computing the feedforward.
ControlOutput paper_controller(const Vehicle& vehicle, const Gains& gains,
                               const ReferenceSample& reference, const ActuatorValues& hover,
                               const State& state);

}  // namespace tiltsim
