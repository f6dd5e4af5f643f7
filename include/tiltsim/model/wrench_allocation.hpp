// Wrench allocation with four independent tilts: the rotor speeds and tilts that give a desired
// body wrench (f_B, tau_B), within the vehicle's rotor-speed and tilt limits. docs/control.md §1,
// Eq. (C1)-(C9).
//
// Rotor i's force lies in the plane normal to its arm: F_i = s_i t_i + c_i e_z with
// (s_i, c_i) = Kf w_i^2 (sin theta_i, cos theta_i) and t_i = a_i(90 deg) (allocation.hpp). Force
// and torque, the reaction torques sigma_i Km w_i^2 a_i included, are linear in X = (s_1, c_1, ...,
// s_4, c_4): [f_B; tau_B] = A X with a constant 6x8 effectiveness matrix A (Eq. (C2)). The solution
// set of A X = w is a plane (null space of dimension 2): the allocator picks the admissible point
// of that plane nearest the minimum-norm solution (Eq. (C5)-(C7)), and when none exists falls back
// in a stated priority (Eq. (C8)).
//
// Ryll, Buelthoff, Giordano, IEEE TCST 23(2), 2015 (this vehicle class); Kamel et al., IEEE RAM
// 2018 (the static allocation on per-rotor force components); Franchi et al., IEEE T-RO 34(2), 2018
// (position before attitude when the full pose is infeasible).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "tiltsim/core/state.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// X = (s_1, c_1, ..., s_4, c_4) [N]: rotor i's force components along t_i and e_z (Eq. (C1)).
using AllocationVector = Eigen::Matrix<double, 2 * kNumRotors, 1>;
// [f_B; tau_B] = A X (Eq. (C2)).
using EffectivenessMatrix = Eigen::Matrix<double, 6, 2 * kNumRotors>;
using WrenchVector = Eigen::Matrix<double, 6, 1>;  // [f_B [N]; tau_B [N m]]

// Index of s_i and c_i in X for rotor `index` (0-based).
constexpr int sine_index(int index) { return 2 * index; }
constexpr int cosine_index(int index) { return 2 * index + 1; }

// A from the geometry alone (arm length, Kf, Km, spin directions, thrust axes of allocation.hpp),
// each rotor's two columns scaled by effectiveness[i] in [0, 1] (1 = healthy, 0 = lost). Eq. (C2).
EffectivenessMatrix effectiveness_matrix(const Vehicle& vehicle,
                                         const RotorVector& effectiveness = RotorVector::Ones());

// X of given rotor speeds [rad/s] and tilts [rad]: (s_i, c_i) = Kf w_i^2 (sin, cos)(theta_i),
// Eq. (C1). (The way back, Eq. (C3), is inside WrenchAllocator::allocate.)
AllocationVector allocation_vector(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                                   const RotorVector& tilts);

// [f_B; tau_B] as one vector, and back.
WrenchVector to_vector(const Wrench& w);
Wrench to_wrench(const WrenchVector& v);

struct AllocationResult {
  ActuatorValues command;  // rotor speeds [rad/s], four independent tilts [rad]
  // The wrench of `command` (A X of its X): when X solves A X = w and the command is X's own, the
  // desired wrench itself (equal to rounding); else A X of the command (saturated, or a tilt held
  // at near-zero force, which changes it by < 1e-9 m g).
  Wrench achieved_B;
  // No admissible X gives the desired wrench: the fallback priority applied (Eq. (C8)); or a
  // rotor was raised to the lower speed limit (Eq. (C9)).
  bool saturated = false;
};

// Everything constant (A, its pseudo-inverse, the null-space basis, the limits) is computed once in
// the constructor; allocate() neither allocates memory nor throws.
class WrenchAllocator {
 public:
  explicit WrenchAllocator(const Vehicle& vehicle,
                           const RotorVector& effectiveness = RotorVector::Ones());

  // The command for `desired_B` (Eq. (C3)-(C9)). `previous_tilts` [rad] are held by rotors whose
  // force is (near) zero, and by lost rotors. Never NaN: a non-finite desired wrench gives zero
  // speeds, the previous tilts and saturated = true.
  AllocationResult allocate(const Wrench& desired_B, const RotorVector& previous_tilts) const;

  // True when an admissible X gives `desired_B` exactly (allocate() would not saturate, up to the
  // lower speed limit): a feasibility test, cheaper than allocate() when the answer is no.
  bool can_allocate(const Wrench& desired_B) const;

  const EffectivenessMatrix& effectiveness() const { return A_; }
  // Dimension of the plane of solutions of A X = w over the healthy rotors' X (2 with four
  // rotors that produce force, 0 with one lost).
  int null_space_dimension() const { return null_dim_; }

 private:
  // Rotor i's admissible set in its (s_i, c_i) plane: the tilt wedge n_j . (s_i, c_i) <= 0 and the
  // speed disc |(s_i, c_i)| <= Kf w_max^2 (Eq. (C6)).
  struct RotorLimits {
    bool healthy = true;                          // effectiveness > 0
    int wedge_count = 0;                          // half-planes of the tilt wedge (1 to 3)
    Eigen::Vector2d normals[3];                   // unit normals in the (s_i, c_i) plane
    double force_max = 0.0;                       // [N] Kf w_max^2 (infinite without a speed limit)
    double force_min = 0.0;                       // [N] Kf w_min^2 (applied by clamping, Eq. (C9))
    Eigen::Matrix2d M = Eigen::Matrix2d::Zero();  // rows of N for (s_i, c_i)
    Eigen::Matrix2d M_inverse = Eigen::Matrix2d::Zero();  // its inverse (when invertible)
    bool M_invertible = false;
    Eigen::Vector2d wedge_normals_z[3];  // M^T n_j: the wedge in the null-space coordinates
  };

  // The admissible X of A X = w nearest the minimum-norm one (Eq. (C4)-(C7)); with `any_point`
  // any admissible X (a feasibility test). nullopt when there is none.
  std::optional<AllocationVector> solve(const WrenchVector& w, bool any_point) const;
  // X respects every rotor's limits within `tol` [N], and A X = w.
  bool admissible(const AllocationVector& X, const WrenchVector& w, double tol) const;
  // [N] the tolerance of the limits for a problem whose minimum-norm solution is X0.
  double tolerance(const AllocationVector& X0) const;
  // Eq. (C8): the prioritised fallback when no admissible X gives w.
  AllocationVector fallback(const WrenchVector& w) const;

  Vehicle vehicle_;
  RotorVector effectiveness_;
  EffectivenessMatrix A_;
  // Pseudo-inverse of A restricted to the healthy rotors' columns (rows of lost rotors zero).
  Eigen::Matrix<double, 2 * kNumRotors, 6> A_pinv_;
  // Orthonormal basis of the null space of A over the healthy rotors (first null_dim_ columns).
  Eigen::Matrix<double, 2 * kNumRotors, 2> N_;
  int null_dim_ = 0;
  bool full_rank_ = true;  // rank A = 6: every w has solutions
  RotorLimits rotors_[kNumRotors];
  double tilt_min_ = -kTiltDomain;  // [rad]
  double tilt_max_ = kTiltDomain;   // [rad]
  double speed_min_ = 0.0;          // [rad/s]
  double speed_max_ = 0.0;          // [rad/s] (infinite without a limit)
  double force_scale_ = 1.0;        // [N] weight m g, scale of the tolerances
};

}  // namespace tiltsim
