// Rotor geometry and allocation: where the rotors are, where their thrust points for given tilts,
// the wrench they produce, and the paper's mixing of speed deviations (Eq. (19)) and tilt
// commands (Eq. (21)). Pure functions of the arm geometry and the current tilts.
//
// Rotor i's hub is r_i in B: r1 = (l,0,0), r2 = (0,l,0), r3 = (-l,0,0), r4 = (0,-l,0).
// Tilt theta_i turns rotor i's thrust axis, right-handed, about the unit vector from hub i to the
// centre, so a1 = (0, s1, c1), a2 = (-s2, 0, c2), a3 = (0, -s3, c3), a4 = (s4, 0, c4).
// Rotor i makes thrust Kf w_i^2 along a_i and reaction torque sigma_i Km w_i^2 a_i with
// sigma = (+1, -1, +1, -1). docs/model.md, Eq. (M5)-(M7).
#pragma once

#include <Eigen/Core>
#include <array>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// The domain of a rotor tilt: |theta_i| < 90 deg; at +-90 deg the thrust is horizontal (Eq. (M7)).
constexpr double kTiltDomainDeg = 90.0;    // [deg]
constexpr double kTiltDomain = 0.5 * kPi;  // [rad]

// sigma_i: sign of rotor i's reaction torque along its thrust axis (the yaw signs of Eq. (4)).
constexpr std::array<double, kNumRotors> kSpinDirection = {+1.0, -1.0, +1.0, -1.0};

// Hub of rotor `index` (0-based: 0 is rotor 1) in B [m].
Eigen::Vector3d rotor_position_B(double arm_length, int index);

// Unit thrust axis a_i in B of rotor `index` (0-based) at tilt `tilt` [rad].
Eigen::Vector3d thrust_axis_B(int index, double tilt);

// Force and torque on the body, expressed in B.
struct Wrench {
  Eigen::Vector3d f_B{0, 0, 0};    // [N]
  Eigen::Vector3d tau_B{0, 0, 0};  // [N m]
};

// Wrench of the four rotors about the centre of mass (no drag):
// f_B = sum Kf w_i^2 a_i, tau_B = sum (r_i x Kf w_i^2 a_i + sigma_i Km w_i^2 a_i). Eq. (M7).
Wrench rotor_wrench_B(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                      const RotorVector& tilts);

// The same with rotor i making only the fraction effectiveness[i] in [0, 1] of its thrust and
// reaction torque (a damaged or lost rotor, docs/faults.md Eq. (X1)): Kf w_i^2 and Km w_i^2
// become e_i Kf w_i^2 and e_i Km w_i^2. The fault path only; the plain overload is unchanged.
Wrench rotor_wrench_B(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                      const RotorVector& tilts, const RotorVector& effectiveness);

// The four thrust axes a_i in B (thrust_axis_B), and the wrench of the effectiveness overload
// from axes computed already (with rotor drag they are held over a step: one set of sines and
// cosines a step, not two). The same operations, so the same values, as the overloads above.
using RotorAxes = std::array<Eigen::Vector3d, kNumRotors>;
RotorAxes thrust_axes_B(const RotorVector& tilts);
Wrench rotor_wrench_B(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                      const RotorAxes& axes, const RotorVector& effectiveness);

// Eq. (19): rotor speeds from (w_h + dw_f, dw_phi, dw_theta, dw_psi), as printed.
const Eigen::Matrix4d& mixing_matrix();

// Tilts of the parallel pairs: theta_3 = -theta_1 and theta_4 = -theta_2 (Theorems 1-2; Eq. (21)
// as corrected, docs/model.md erratum E5).
RotorVector pair_tilts(double tilt_1, double tilt_2);

}  // namespace tiltsim
