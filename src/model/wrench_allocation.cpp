#include "tiltsim/model/wrench_allocation.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace tiltsim {
namespace {

constexpr int kX = 2 * kNumRotors;  // size of X
constexpr int kW = 6;               // size of a wrench
// A singular value below this fraction of the largest counts as zero (rank decisions).
constexpr double kRankTolerance = 1e-10;
// A rotor force below this fraction of the weight m g holds the previous tilt (atan2 is undefined
// at the origin and meaningless next to it): 1e-9 m g is 4.6 nN for configs/vehicle.yaml.
constexpr double kHoldForceFraction = 1e-9;

}  // namespace

WrenchVector to_vector(const Wrench& w) {
  WrenchVector v;
  v << w.f_B, w.tau_B;
  return v;
}

Wrench to_wrench(const WrenchVector& v) {
  Wrench w;
  w.f_B = v.head<3>();
  w.tau_B = v.tail<3>();
  return w;
}

EffectivenessMatrix effectiveness_matrix(const Vehicle& vehicle, const RotorVector& effectiveness) {
  // docs/control.md Eq. (C2): rotor i's force F_i = s_i t_i + c_i e_z (t_i = a_i(90 deg), e_z =
  // a_i(0), allocation.hpp) and torque r_i x F_i + sigma_i (Km / Kf) F_i (Eq. (M7) with
  // Kf w_i^2 a_i = F_i).
  const double k = vehicle.torque_coefficient / vehicle.thrust_coefficient;  // [m] Km / Kf
  EffectivenessMatrix A = EffectivenessMatrix::Zero();
  for (int i = 0; i < kNumRotors; ++i) {
    const Eigen::Vector3d r = rotor_position_B(vehicle.arm_length, i);
    const double sigma = kSpinDirection[static_cast<std::size_t>(i)];
    const Eigen::Vector3d t = thrust_axis_B(i, kTiltDomain);
    // thrust_axis_B at 90 deg rounds cos(pi/2) = 6e-17: t_i has exactly one nonzero entry, +-1.
    const Eigen::Vector3d t_i = t.array().round().matrix();
    const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
    const double e = effectiveness[i];
    A.block<3, 1>(0, sine_index(i)) = e * t_i;
    A.block<3, 1>(3, sine_index(i)) = e * (r.cross(t_i) + sigma * k * t_i);
    A.block<3, 1>(0, cosine_index(i)) = e * e_z;
    A.block<3, 1>(3, cosine_index(i)) = e * (r.cross(e_z) + sigma * k * e_z);
  }
  return A;
}

AllocationVector allocation_vector(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                                   const RotorVector& tilts) {
  // Eq. (C1): (s_i, c_i) = Kf w_i^2 (sin theta_i, cos theta_i).
  AllocationVector X;
  for (int i = 0; i < kNumRotors; ++i) {
    const double thrust = vehicle.thrust_coefficient * rotor_speeds[i] * rotor_speeds[i];
    X[sine_index(i)] = thrust * std::sin(tilts[i]);
    X[cosine_index(i)] = thrust * std::cos(tilts[i]);
  }
  return X;
}

WrenchAllocator::WrenchAllocator(const Vehicle& vehicle, const RotorVector& effectiveness)
    : vehicle_(vehicle), effectiveness_(effectiveness) {
  A_ = effectiveness_matrix(vehicle, effectiveness);
  force_scale_ = vehicle.mass * vehicle.gravity;

  // Eq. (C4): the minimum-norm solution X0 = A^+ w. A lost rotor's columns are zero, so its rows
  // of A^+ are zero too: its X stays 0.
  const Eigen::JacobiSVD<EffectivenessMatrix> svd(A_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  const double cutoff = kRankTolerance * sv[0];
  A_pinv_.setZero();
  for (int j = 0; j < kW; ++j) {
    if (sv[j] > cutoff) {
      A_pinv_ += svd.matrixV().col(j) * (svd.matrixU().col(j).transpose() / sv[j]);
    }
  }

  // Eq. (C5): the null space over the healthy rotors: null([A; E]) with E selecting the lost
  // rotors' coordinates (their X is pinned to 0).
  int lost = 0;
  for (int i = 0; i < kNumRotors; ++i) lost += effectiveness[i] > 0.0 ? 0 : 1;
  Eigen::MatrixXd stacked = Eigen::MatrixXd::Zero(kW + 2 * lost, kX);
  stacked.topRows(kW) = A_ / std::max(sv[0], 1e-300);
  int row = kW;
  for (int i = 0; i < kNumRotors; ++i) {
    if (effectiveness[i] > 0.0) continue;
    stacked(row++, sine_index(i)) = 1.0;
    stacked(row++, cosine_index(i)) = 1.0;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> null_svd(stacked, Eigen::ComputeFullV);
  const Eigen::VectorXd& nsv = null_svd.singularValues();
  int rank = 0;
  for (Eigen::Index j = 0; j < nsv.size(); ++j) rank += nsv[j] > kRankTolerance * nsv[0] ? 1 : 0;
  null_dim_ = kX - rank;
  N_.setZero();
  for (int j = 0; j < std::min(null_dim_, 2); ++j) N_.col(j) = null_svd.matrixV().col(rank + j);
}

AllocationResult WrenchAllocator::allocate(const Wrench& desired_B,
                                           const RotorVector& previous_tilts) const {
  AllocationResult result;
  const WrenchVector w = to_vector(desired_B);
  AllocationVector X = AllocationVector::Zero();
  if (w.allFinite()) {
    X = A_pinv_ * w;  // Eq. (C4)
  } else {
    result.saturated = true;
  }

  // Eq. (C3): speeds and tilts from each rotor's force.
  const double hold_force = kHoldForceFraction * force_scale_;
  for (int i = 0; i < kNumRotors; ++i) {
    const double s = X[sine_index(i)], c = X[cosine_index(i)];
    const double force = std::hypot(s, c);
    const double previous = std::isfinite(previous_tilts[i]) ? previous_tilts[i] : 0.0;
    if (!(effectiveness_[i] > 0.0) || !(force > hold_force)) {
      result.command.tilts[i] = previous;
    } else {
      result.command.tilts[i] = std::atan2(s, c);
    }
    result.command.rotor_speeds[i] = std::sqrt(force / vehicle_.thrust_coefficient);
  }
  const AllocationVector applied =
      allocation_vector(vehicle_, result.command.rotor_speeds, result.command.tilts);
  result.achieved_B = to_wrench(A_ * applied);
  return result;
}

}  // namespace tiltsim
