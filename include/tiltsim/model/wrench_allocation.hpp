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

// X of given rotor speeds [rad/s] and tilts [rad] (Eq. (C1)), and back: w_i = sqrt(|(s_i, c_i)| /
// Kf), theta_i = atan2(s_i, c_i) (Eq. (C3)); a rotor whose force is below `hold_force` [N] keeps
// previous_tilts[i] (atan2 is undefined at the origin).
AllocationVector allocation_vector(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                                   const RotorVector& tilts);

WrenchVector to_vector(const Wrench& w);
Wrench to_wrench(const WrenchVector& v);

struct AllocationResult {
  ActuatorValues command;  // rotor speeds [rad/s], four independent tilts [rad]
  Wrench achieved_B;       // A X of the chosen X (== desired unless saturated)
  bool saturated =
      false;  // no admissible X gives the desired wrench: the fallback priority applied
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

  const EffectivenessMatrix& effectiveness() const { return A_; }
  // Dimension of the plane of solutions of A X = w over the healthy rotors' X (2 with four
  // rotors that produce force, 0 with one lost).
  int null_space_dimension() const { return null_dim_; }

 private:
  Vehicle vehicle_;
  RotorVector effectiveness_;
  EffectivenessMatrix A_;
  // Pseudo-inverse of A restricted to the healthy rotors' columns (rows of lost rotors zero).
  Eigen::Matrix<double, 2 * kNumRotors, 6> A_pinv_;
  // Orthonormal basis of the null space of A over the healthy rotors (first null_dim_ columns).
  Eigen::Matrix<double, 2 * kNumRotors, 2> N_;
  int null_dim_ = 0;
  double force_scale_ = 1.0;  // [N] weight m g, scale of the tolerances
};

}  // namespace tiltsim
