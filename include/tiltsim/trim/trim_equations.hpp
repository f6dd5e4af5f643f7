// The trim equations: the rigid body at rest at a given attitude, with the pairs tilted in
// parallel (theta_3 = -theta_1, theta_4 = -theta_2), in force and torque balance. docs/trim.md,
// Eq. (T1)-(T4).
//
// Unknowns: the four rotor thrusts T_i = Kf w_i^2 [N] and the two pair tilts [rad]. The balance is
// linear in w_i^2, so the thrusts (not the speeds) are the unknowns: the sign of w_i is not
// physical (w and -w give the same thrust), and a trim that would need w_i^2 < 0 shows as T_i < 0
// instead of stalling a solver at w_i = 0, where d(w_i^2)/dw_i vanishes.
//
// Residual, six equations in newtons (the torques divided by the arm length l, so that all rows
// have the same unit and size):
//   r_F   = R_WB f_B - m g e_z                      (3)   force balance in W
//   r_tau = tau_B / l                               (3)   torque balance in B
// with f_B, tau_B the rotor wrench of allocation.hpp (docs/model.md Eq. (M7)).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

using Vector6d = Eigen::Matrix<double, 6, 1>;
// The unknowns x = (T_1..T_4, theta_1, theta_2) of pack(): theta_1 is x[kTilt1Unknown].
constexpr int kTilt1Unknown = kNumRotors;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct TrimUnknowns {
  RotorVector thrusts = RotorVector::Zero();  // [N] T_i = Kf w_i^2 (may be < 0 while solving)
  double tilt_1 = 0.0;                        // [rad] theta_1 = -theta_3
  double tilt_2 = 0.0;                        // [rad] theta_2 = -theta_4
};

// The flat vector (T_1, T_2, T_3, T_4, theta_1, theta_2) the solver works on, and back.
Vector6d pack(const TrimUnknowns& u);
TrimUnknowns unpack(const Vector6d& x);

// Thrusts from rotor speeds and pair tilts from the tilts of rotors 1 and 2 (rotors 3 and 4 are
// taken as their mirror images), e.g. to start from theorem_hover().
TrimUnknowns unknowns_from_actuators(const Vehicle& vehicle, const ActuatorValues& actuators);

// Rotor speeds sqrt(T_i / Kf) and tilts (theta_1, theta_2, -theta_1, -theta_2). Every thrust must
// be >= 0.
ActuatorValues actuators_from_unknowns(const Vehicle& vehicle, const TrimUnknowns& u);

class TrimEquations {
 public:
  TrimEquations(const Vehicle& vehicle, const EulerAngles& attitude);

  // r(u) = (R_WB f_B - m g e_z, tau_B / l) [N].
  Vector6d residual(const TrimUnknowns& u) const;

  // dr/du, analytic: docs/trim.md Eq. (T3). Columns: d/dT_1..d/dT_4, d/dtheta_1, d/dtheta_2.
  Matrix6d jacobian(const TrimUnknowns& u) const;

  // Powell's hybrid method (Eigen's HybridNonLinearSolver) with the analytic Jacobian, from
  // `guess`. Returns the root when the residual reaches rounding level (relative_residual() <=
  // kTrimResidualTolerance, trim.hpp), nullopt otherwise. No limits are applied here.
  std::optional<TrimUnknowns> solve(const TrimUnknowns& guess) const;

  // max(|r_F|, |r_tau|) / (m g): |R_WB f_B - m g e_z| / (m g) and |tau_B| / (m g l).
  double relative_residual(const TrimUnknowns& u) const;

  const Vehicle& vehicle() const { return vehicle_; }
  const EulerAngles& attitude() const { return attitude_; }

 private:
  const Vehicle& vehicle_;
  EulerAngles attitude_;
  Eigen::Matrix3d R_WB_;
};

// Km = 0: the thrust split between the pairs is free (a one-parameter family of trims). The member
// with four equal speeds (the theorems'), in closed form, docs/trim.md Eq. (T6). Its tilts may lie
// beyond +-90 deg (the caller checks the limits); nullopt when the attitude is not upright
// (cos(roll) cos(pitch) <= 0).
std::optional<TrimUnknowns> equal_speed_trim(const Vehicle& vehicle, const EulerAngles& attitude);

}  // namespace tiltsim
