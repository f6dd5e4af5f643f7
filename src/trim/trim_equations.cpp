#include "tiltsim/trim/trim_equations.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/NonLinearOptimization>

#include "tiltsim/model/allocation.hpp"
#include "tiltsim/trim/trim.hpp"

namespace tiltsim {
namespace {

// Force and torque of rotor `index` per newton of its thrust, at tilt `tilt` [rad]: the terms of
// docs/model.md Eq. (M7) for w_i^2 = 1 / Kf, i.e. a_i and r_i x a_i + sigma_i (Km / Kf) a_i
// (allocation.hpp's thrust_axis_B, rotor_position_B, kSpinDirection). Eq. (M7) is linear in w_i^2,
// so T_i times this column is rotor i's share of rotor_wrench_B (tests/unit/trim/test_trim.cpp
// checks the sum against it; every trim returned is checked with rotor_wrench_B itself, trim.cpp).
Wrench unit_rotor_wrench(const Vehicle& vehicle, int index, double tilt) {
  const Eigen::Vector3d a = thrust_axis_B(index, tilt);
  Wrench w;
  w.f_B = a;
  w.tau_B = rotor_position_B(vehicle.arm_length, index).cross(a) +
            (kSpinDirection[static_cast<std::size_t>(index)] * vehicle.torque_coefficient /
             vehicle.thrust_coefficient) *
                a;
  return w;
}

// Rotor tilts (theta_1, theta_2, -theta_1, -theta_2) and d(tilt_i)/d(pair tilt): +1, +1, -1, -1.
constexpr double kPairSign[kNumRotors] = {+1.0, +1.0, -1.0, -1.0};

RotorVector rotor_tilts(const TrimUnknowns& u) { return pair_tilts(u.tilt_1, u.tilt_2); }

// max(|r_F|, |r_tau|) / (m g) of a residual r = (r_F, r_tau) [N].
double relative_norm(const Vector6d& r, const Vehicle& vehicle) {
  return std::max(r.head<3>().norm(), r.tail<3>().norm()) / (vehicle.mass * vehicle.gravity);
}

// The solver stops as soon as an evaluated point has a relative residual at or below this, i.e.
// at the rounding floor (a few eps): past it, further iterations only shuffle the last bits.
constexpr double kStopResidual = 1e-15;

// Adapter to Eigen's MINPACK port: f(x) and its Jacobian on dynamic vectors. A point whose
// residual is at the rounding floor is kept in `converged` and ends the solve (a negative return
// asks the solver to stop; it would not keep a trial point as its own x).
struct HybridFunctor {
  const TrimEquations& equations;
  std::optional<Vector6d>& converged;
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const Vector6d r = equations.residual(unpack(Vector6d(x)));
    f = r;
    if (relative_norm(r, equations.vehicle()) <= kStopResidual) {
      converged = Vector6d(x);
      return -1;
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    J = equations.jacobian(unpack(Vector6d(x)));
    return 0;
  }
};

}  // namespace

Vector6d pack(const TrimUnknowns& u) {
  Vector6d x;
  x << u.thrusts, u.tilt_1, u.tilt_2;
  return x;
}

TrimUnknowns unpack(const Vector6d& x) {
  TrimUnknowns u;
  u.thrusts = x.head<kNumRotors>();
  u.tilt_1 = x[kTilt1Unknown];
  u.tilt_2 = x[kTilt1Unknown + 1];
  return u;
}

TrimUnknowns unknowns_from_actuators(const Vehicle& vehicle, const ActuatorValues& actuators) {
  TrimUnknowns u;
  u.thrusts = vehicle.thrust_coefficient * actuators.rotor_speeds.array().square().matrix();
  u.tilt_1 = actuators.tilts[0];
  u.tilt_2 = actuators.tilts[1];
  return u;
}

ActuatorValues actuators_from_unknowns(const Vehicle& vehicle, const TrimUnknowns& u) {
  ActuatorValues a;
  for (int i = 0; i < kNumRotors; ++i) {
    a.rotor_speeds[i] = std::sqrt(u.thrusts[i] / vehicle.thrust_coefficient);
  }
  a.tilts = rotor_tilts(u);
  return a;
}

TrimEquations::TrimEquations(const Vehicle& vehicle, const EulerAngles& attitude)
    : vehicle_(vehicle), attitude_(attitude), R_WB_(rotation_from_euler(attitude)) {}

Vector6d TrimEquations::residual(const TrimUnknowns& u) const {
  // docs/trim.md Eq. (T1).
  const RotorVector tilts = rotor_tilts(u);
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero(), tau_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumRotors; ++i) {
    const Wrench w = unit_rotor_wrench(vehicle_, i, tilts[i]);
    f_B += u.thrusts[i] * w.f_B;
    tau_B += u.thrusts[i] * w.tau_B;
  }
  Vector6d r;
  r.head<3>() = R_WB_ * f_B - Eigen::Vector3d(0.0, 0.0, vehicle_.mass * vehicle_.gravity);
  r.tail<3>() = tau_B / vehicle_.arm_length;
  return r;
}

Matrix6d TrimEquations::jacobian(const TrimUnknowns& u) const {
  // docs/trim.md Eq. (T3). The wrench is linear in T_i (columns 0-3) and in the axis a_i, and
  // d a_i / d theta_i = a_i(theta_i + pi/2) (Eq. (M6): a_i = cos(theta_i) e_z + sin(theta_i) b_i
  // with b_i fixed), so each tilt column is the unit wrench at the tilt turned by a right angle,
  // times T_i and the chain-rule sign of theta_3 = -theta_1, theta_4 = -theta_2.
  const RotorVector tilts = rotor_tilts(u);
  Matrix6d J = Matrix6d::Zero();
  for (int i = 0; i < kNumRotors; ++i) {
    const Wrench w = unit_rotor_wrench(vehicle_, i, tilts[i]);
    J.block<3, 1>(0, i) = R_WB_ * w.f_B;
    J.block<3, 1>(3, i) = w.tau_B / vehicle_.arm_length;
    const Wrench dw = unit_rotor_wrench(vehicle_, i, tilts[i] + 0.5 * kPi);
    const int pair_column = kTilt1Unknown + i % 2;  // rotors 1, 3 -> theta_1; 2, 4 -> theta_2
    const double scale = u.thrusts[i] * kPairSign[i];
    J.block<3, 1>(0, pair_column) += scale * (R_WB_ * dw.f_B);
    J.block<3, 1>(3, pair_column) += scale * (dw.tau_B / vehicle_.arm_length);
  }
  return J;
}

double TrimEquations::relative_residual(const TrimUnknowns& u) const {
  return relative_norm(residual(u), vehicle_);
}

std::optional<TrimUnknowns> TrimEquations::solve(const TrimUnknowns& guess) const {
  Eigen::VectorXd x = pack(guess);
  if (!x.allFinite()) return std::nullopt;
  std::optional<Vector6d> converged;
  HybridFunctor functor{*this, converged};
  Eigen::HybridNonLinearSolver<HybridFunctor> solver(functor);
  // Iterate until the residual reaches the rounding floor (the functor stops the solver) or the
  // step is at the level of rounding; whether the root is good enough is decided by the residual
  // below, not by the solver's status. From a guess near the root Newton's quadratic convergence
  // takes a handful of evaluations; 40 leaves room for the dogleg's trust-region steps and makes
  // a start from which there is no root fail fast.
  solver.parameters.xtol = 1e-15;
  solver.parameters.maxfev = 40;
  solver.solve(x);
  if (converged) x = *converged;
  if (!x.allFinite()) return std::nullopt;
  const TrimUnknowns root = unpack(Vector6d(x));
  if (!(relative_residual(root) <= kTrimResidualTolerance)) return std::nullopt;
  return root;
}

std::optional<TrimUnknowns> equal_speed_trim(const Vehicle& vehicle, const EulerAngles& attitude) {
  // docs/trim.md Eq. (T6). With equal thrusts T and parallel pairs, f_B = P (-s2, s1, c1 + c2),
  // P = 2 T, must equal m g R_WB^T e_z = (A', B, C) with A = -A' = m g sin(pitch),
  // B = m g cos(pitch) sin(roll), C = m g cos(pitch) cos(roll). Then
  // P cos(theta_2) = (C^2 + B^2 - A^2) / (2 C), P cos(theta_1) = (C^2 + A^2 - B^2) / (2 C),
  // P sin(theta_2) = A, P sin(theta_1) = B. Torques vanish: equal thrusts, Km = 0.
  const double weight = vehicle.mass * vehicle.gravity;
  const double A = weight * std::sin(attitude.pitch);
  const double B = weight * std::cos(attitude.pitch) * std::sin(attitude.roll);
  const double C = weight * std::cos(attitude.pitch) * std::cos(attitude.roll);
  if (!(C > 0.0)) return std::nullopt;
  const double P_c2 = (C * C + B * B - A * A) / (2.0 * C);
  const double P_c1 = (C * C + A * A - B * B) / (2.0 * C);
  TrimUnknowns u;
  u.tilt_1 = std::atan2(B, P_c1);
  u.tilt_2 = std::atan2(A, P_c2);
  const double P = std::hypot(A, P_c2);
  u.thrusts.setConstant(0.5 * P);
  return u;
}

}  // namespace tiltsim
