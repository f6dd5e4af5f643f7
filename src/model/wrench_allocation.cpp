#include "tiltsim/model/wrench_allocation.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plane_search.hpp"

namespace tiltsim {
namespace {

constexpr int kX = 2 * kNumRotors;  // size of X
constexpr int kW = 6;               // size of a wrench
// A singular value below this fraction of the largest counts as zero (rank decisions).
constexpr double kRankTolerance = 1e-10;
// A rotor force below this fraction of the weight m g holds the previous tilt (atan2 is undefined
// at the origin and meaningless next to it): 1e-9 m g is 4.6 nN for configs/vehicle.yaml.
constexpr double kHoldForceFraction = 1e-9;
// A limit counts as respected when violated by less than this fraction of m g + |X0| [N]:
// candidates on a limit's boundary miss it by rounding only (~1e-16 |X|); the command is clamped
// into the limits exactly afterwards (Eq. (C9)), so no limit is ever exceeded.
constexpr double kFeasibilityFraction = 1e-13;
// The fallback's scale factors are found by bisection to 2^-kBisectionSteps (Eq. (C8)).
constexpr int kBisectionSteps = 40;
// A 2x2 block of N counts as invertible when its smaller singular value exceeds this fraction of
// the larger (it always does with four healthy rotors, docs/control.md §1.3).
constexpr double kInvertibleTolerance = 1e-9;
// The components of a wrench vector, in the order the fallback gives them up (Eq. (C8)): yaw
// torque first, then roll and pitch torque, then lateral force, vertical force last.
// Components of [f_B; tau_B]: f_x f_y f_z tau_x tau_y tau_z.
constexpr int kForceX = 0, kForceZ = 2, kTorqueX = 3, kTorqueZ = 5;
struct PriorityGroup {
  int first;  // first component of the group
  int count;  // adjacent components in it
};
constexpr PriorityGroup kGiveUpOrder[] = {
    {kTorqueZ, 1},  // yaw torque
    {kTorqueX, 2},  // roll and pitch torque
    {kForceX, 2},   // lateral force
    {kForceZ, 1},   // vertical force
};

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
  full_rank_ = sv[kW - 1] > cutoff;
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

  // Eq. (C6): each rotor's admissible set in its (s_i, c_i) plane.
  const ActuatorParams& act = vehicle.actuators;
  tilt_min_ = std::max(act.min_tilt, -kTiltDomain);
  tilt_max_ = std::min(act.max_tilt, kTiltDomain);
  speed_min_ = std::max(act.min_rotor_speed, 0.0);
  speed_max_ = act.max_rotor_speed;
  const double Kf = vehicle.thrust_coefficient;
  for (int i = 0; i < kNumRotors; ++i) {
    RotorLimits& r = rotors_[i];
    r.healthy = effectiveness[i] > 0.0;
    r.force_max = std::isfinite(speed_max_) ? Kf * speed_max_ * speed_max_
                                            : std::numeric_limits<double>::infinity();
    r.force_min = Kf * speed_min_ * speed_min_;
    // theta <= theta_max: s cos(theta_max) - c sin(theta_max) <= 0; theta >= theta_min likewise.
    // A span of 180 deg leaves c >= 0 (|theta| <= 90 deg); a span of 0 needs c >= 0 too (the
    // two half-planes meet in a line).
    const double span = tilt_max_ - tilt_min_;
    r.wedge_count = 0;
    if (span >= 2.0 * kTiltDomain * (1.0 - 1e-15)) {
      r.normals[r.wedge_count++] = {0.0, -1.0};
    } else {
      r.normals[r.wedge_count++] = {std::cos(tilt_max_), -std::sin(tilt_max_)};
      r.normals[r.wedge_count++] = {-std::cos(tilt_min_), std::sin(tilt_min_)};
      if (span < 1e-9) r.normals[r.wedge_count++] = {0.0, -1.0};
    }
    r.M = N_.middleRows<2>(sine_index(i));
    const Eigen::JacobiSVD<Eigen::Matrix2d> msvd(r.M);
    r.M_invertible = msvd.singularValues()[1] > kInvertibleTolerance * msvd.singularValues()[0];
    if (r.M_invertible) r.M_inverse = r.M.inverse();
    for (int j = 0; j < r.wedge_count; ++j) r.wedge_normals_z[j] = r.M.transpose() * r.normals[j];
  }
}

double WrenchAllocator::tolerance(const AllocationVector& X0) const {
  return kFeasibilityFraction * (force_scale_ + X0.cwiseAbs().maxCoeff());
}

bool WrenchAllocator::admissible(const AllocationVector& X, const WrenchVector& w,
                                 double tol) const {
  for (int i = 0; i < kNumRotors; ++i) {
    const RotorLimits& r = rotors_[i];
    if (!r.healthy) continue;
    const Eigen::Vector2d x = X.segment<2>(sine_index(i));
    for (int j = 0; j < r.wedge_count; ++j) {
      if (!(r.normals[j].dot(x) <= tol)) return false;
    }
    if (!(x.norm() <= r.force_max + tol)) return false;
  }
  // A X = w: exact for any X0 + N z when A has rank 6; checked for a rank-deficient A (two or more
  // rotors lost), whose X0 is a least-squares solution.
  if (full_rank_) return true;
  const WrenchVector e = A_ * X - w;
  const double l = vehicle_.arm_length;
  return e.head<3>().norm() <= tol && e.tail<3>().norm() <= tol * l;
}

std::optional<AllocationVector> WrenchAllocator::solve(const WrenchVector& w,
                                                       bool any_point) const {
  const AllocationVector X0 = A_pinv_ * w;  // Eq. (C4)
  const double tol = tolerance(X0);
  if (admissible(X0, w, tol)) return X0;
  if (null_dim_ != 2) return std::nullopt;  // X0 is the only solution (or none is exact)

  // Eq. (C7): the plane X0 + N z; each rotor's limits in z.
  detail::PlaneRegion region;
  for (int i = 0; i < kNumRotors; ++i) {
    const RotorLimits& r = rotors_[i];
    if (!r.healthy) continue;
    const Eigen::Vector2d p = X0.segment<2>(sine_index(i));
    for (int j = 0; j < r.wedge_count; ++j) {
      // n . (p + M z) <= 0  <=>  (M^T n) . z <= -n . p
      if (r.wedge_normals_z[j].squaredNorm() > 0.0) {
        region.add_line(r.wedge_normals_z[j], -r.normals[j].dot(p));
      } else if (r.normals[j].dot(p) > tol) {
        return std::nullopt;  // this rotor's force does not move in the plane and breaks the limit
      }
    }
    if (std::isfinite(r.force_max) && r.M_invertible) {
      region.add_ellipse(p, r.M, r.M_inverse, r.force_max);
    }
  }
  const std::optional<Eigen::Vector2d> z = region.nearest_to_origin(tol, any_point);
  if (!z) return std::nullopt;
  const AllocationVector X = X0 + N_.leftCols<2>() * *z;
  // A rotor whose block of N is singular had its speed limit left out of the search (never with
  // this geometry's four healthy rotors); such an X is refused here, and the fallback applies.
  if (!admissible(X, w, tol)) return std::nullopt;
  return X;
}

AllocationVector WrenchAllocator::fallback(const WrenchVector& w) const {
  // Eq. (C8): give up the components in kGiveUpOrder, each scaled towards zero by the largest
  // factor in [0, 1] that leaves an admissible X (bisection), the ones before it already zero.
  WrenchVector current = w;
  for (const PriorityGroup& g : kGiveUpOrder) {
    WrenchVector trial = current;
    trial.segment(g.first, g.count).setZero();
    if (!solve(trial, true)) {
      current = trial;
      continue;
    }
    double lo = 0.0, hi = 1.0;  // lo: admissible, hi: not
    for (int k = 0; k < kBisectionSteps; ++k) {
      const double mid = 0.5 * (lo + hi);
      trial.segment(g.first, g.count) = mid * w.segment(g.first, g.count);
      if (solve(trial, true)) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    trial.segment(g.first, g.count) = lo * w.segment(g.first, g.count);
    if (const std::optional<AllocationVector> X = solve(trial, false)) return *X;
    current = trial;
  }
  return AllocationVector::Zero();  // the zero wrench: always admissible
}

bool WrenchAllocator::can_allocate(const Wrench& desired_B) const {
  const WrenchVector w = to_vector(desired_B);
  return w.allFinite() && solve(w, true).has_value();
}

AllocationResult WrenchAllocator::allocate(const Wrench& desired_B,
                                           const RotorVector& previous_tilts) const {
  AllocationResult result;
  const WrenchVector w = to_vector(desired_B);
  AllocationVector X = AllocationVector::Zero();
  // A wrench beyond 1e100 N is no request a rotor can meet; refusing it early keeps every
  // intermediate (squares of X) finite.
  constexpr double kLargest = 1e100;
  if (!w.allFinite() || w.cwiseAbs().maxCoeff() > kLargest) {
    result.saturated = true;
    if (w.allFinite()) X = fallback(w * (kLargest / w.cwiseAbs().maxCoeff()));
  } else if (const std::optional<AllocationVector> exact = solve(w, false)) {
    X = *exact;
  } else {
    result.saturated = true;
    X = fallback(w);
  }

  // Eq. (C3) and (C9): speeds and tilts from each rotor's force, clamped into the limits.
  const double hold_force = kHoldForceFraction * force_scale_;
  bool reproduces_X = true;  // the command's X is X itself (no tilt held, nothing clamped)
  for (int i = 0; i < kNumRotors; ++i) {
    const double s = X[sine_index(i)], c = X[cosine_index(i)];
    const double force = std::sqrt(s * s + c * c);  // |X| < 1e101 (w is capped): no overflow
    const double previous = std::isfinite(previous_tilts[i]) ? previous_tilts[i] : 0.0;
    double tilt = previous;
    double speed = 0.0;
    if (rotors_[i].healthy) {
      if (force > hold_force) {
        tilt = std::atan2(s, c);
      } else {
        reproduces_X = false;
      }
      speed = std::sqrt(force / vehicle_.thrust_coefficient);
      if (speed < speed_min_) {
        // Eq. (C9): the lower speed limit is not convex in X; it is met by raising the speed.
        if (speed < speed_min_ * (1.0 - 1e-12)) result.saturated = true;
        speed = speed_min_;
        reproduces_X = false;
      }
      if (speed > speed_max_) {
        speed = speed_max_;
        reproduces_X = false;
      }
    }
    const double clamped = std::clamp(tilt, tilt_min_, tilt_max_);
    if (clamped != tilt) reproduces_X = false;
    result.command.tilts[i] = clamped;
    result.command.rotor_speeds[i] = speed;
  }
  // The wrench of the command: the desired one when X solves A X = w and the command is X's own
  // (A X = w to rounding: no product needed), else A X of the command's X.
  if (reproduces_X && !result.saturated) {
    result.achieved_B = desired_B;
  } else {
    result.achieved_B =
        to_wrench(A_ * (reproduces_X ? X
                                     : allocation_vector(vehicle_, result.command.rotor_speeds,
                                                         result.command.tilts)));
  }
  return result;
}

}  // namespace tiltsim
