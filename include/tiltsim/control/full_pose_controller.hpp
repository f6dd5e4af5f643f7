// The full-pose controller (`controller: {law: full_pose}`): position and attitude tracked
// separately, which the four independent tilts make possible. docs/control.md §2:
//   position loop, a PD on the minimum-jerk reference with its acceleration feedforward, gives the
//   world force f_W (C10); the attitude loop, the geometric PD on SO(3) of Lee, Leok & McClamroch
//   (CDC 2010), tracks the attitude schedule with its rate feedforward and gives the body torque
//   tau_B (C11)-(C14); the wrench allocation (wrench_allocation.hpp) turns (R_WB^T f_W, tau_B) into
//   rotor speeds and four independent tilts.
// Pure functions; the allocator (the constant part, built from the geometry) is made once per run.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/model/wrench_allocation.hpp"

namespace tiltsim {

// The closed-loop law of a scenario (`controller.law`).
enum class ControlLaw {
  kPaper,     // the paper's PD controller (paper_controller.hpp), paired tilts
  kFullPose,  // this controller, four independent tilts
};

inline constexpr EnumNames<ControlLaw, 2> kControlLawNames = {{
    {ControlLaw::kPaper, "paper"},
    {ControlLaw::kFullPose, "full_pose"},
}};
static_assert(lists_each_enumerator_in_order(kControlLawNames));

constexpr std::string_view control_law_name(ControlLaw law) {
  return enum_name(kControlLawNames, law);
}

// Gains of the full-pose controller (configs/gains_full_pose.yaml), every one > 0. The attitude
// gains are normalised by the inertia J (diagonal): tau = -J (kp_attitude o e_R + kd_attitude o
// e_w) + ..., so each axis has the closed-loop frequency sqrt(kp) whatever its inertia.
struct FullPoseGains {
  Eigen::Vector3d kp_position{0, 0, 0};  // [1/s^2] per world axis x, y, z (C10)
  Eigen::Vector3d kd_position{0, 0, 0};  // [1/s]   per world axis (C10)
  Eigen::Vector3d kp_attitude{0, 0, 0};  // [1/s^2] per body axis, times J: [N m/rad] (C13)
  Eigen::Vector3d kd_attitude{0, 0, 0};  // [1/s]   per body axis, times J: [N m/(rad/s)] (C13)
};

// The attitude to hold, D, at one instant: R_WD from the schedule's Euler angles (Eq. (1)), its
// angular velocity w_WD_D = E(phi, theta) (phi_dot, theta_dot, psi_dot) (docs/model.md Eq. (M4))
// and its angular acceleration dw_WD_D = E_dot (phi_dot, theta_dot, psi_dot), exact within a
// segment of the piecewise-linear schedule (the Euler-angle accelerations are zero there) (C12).
struct AttitudeTarget {
  Eigen::Matrix3d R_WD = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w_WD_D{0, 0, 0};   // [rad/s]
  Eigen::Vector3d dw_WD_D{0, 0, 0};  // [rad/s^2]
};

AttitudeTarget attitude_target(const EulerAngles& attitude, const EulerAngles& attitude_rate);

// (C10): f_W = m (r_ddot_T + kp o (r_T - p_WB) + kd o (r_dot_T - v_WB) + g e_z)  [N].
Eigen::Vector3d position_force_W(const Vehicle& vehicle, const FullPoseGains& gains,
                                 const ReferenceSample& reference, const State& state);

// The attitude errors of Lee et al. (2010), Eq. (10)-(11): e_R = 1/2 vee(R_WD^T R_WB - R_WB^T
// R_WD) and e_w = w_WB_B - R_WB^T R_WD w_WD_D (C11).
struct AttitudeError {
  Eigen::Vector3d e_R{0, 0, 0};  // [-] (sin of the error angle times its axis, for small errors)
  Eigen::Vector3d e_w{0, 0, 0};  // [rad/s]
};
AttitudeError attitude_error(const AttitudeTarget& target, const Eigen::Matrix3d& R_WB,
                             const Eigen::Vector3d& w_WB_B);

// (C13): tau_B = -J (kp o e_R + kd o e_w) + w x J w - J (w^ R^T R_d w_d - R^T R_d dw_d)  [N m].
Eigen::Vector3d attitude_torque_B(const Vehicle& vehicle, const FullPoseGains& gains,
                                  const AttitudeTarget& target, const Eigen::Matrix3d& R_WB,
                                  const Eigen::Vector3d& w_WB_B);

struct FullPoseOutput {
  ActuatorValues command;  // rotor speeds [rad/s] and four independent tilts [rad], over [t, t+dt)
  Wrench desired_B;        // (R_WB^T f_W, tau_B), what the allocation was asked for
  Wrench achieved_B;       // what the command gives (equal to desired_B unless saturated)
  bool saturated = false;  // the allocation could not give desired_B within the limits
  EulerAngles attitude;    // [rad] the measured attitude (of state.q_WB), for the metrics
};

// One step of the controller (C10)-(C14). `previous_tilts` [rad] are held by a rotor whose force
// is near zero (wrench_allocation.hpp).
FullPoseOutput full_pose_controller(const Vehicle& vehicle, const FullPoseGains& gains,
                                    const WrenchAllocator& allocator,
                                    const ReferenceSample& reference, const AttitudeTarget& target,
                                    const RotorVector& previous_tilts, const State& state);

// The rest wrench at `attitude` (the body force m g R_WB^T e_z, no torque) and whether the
// allocator gives it without saturating: the load-time check that a schedule entry can be held.
bool rest_attitude_feasible(const Vehicle& vehicle, const WrenchAllocator& allocator,
                            const EulerAngles& attitude);

}  // namespace tiltsim
