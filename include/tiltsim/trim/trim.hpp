// Trim: the exact tilted hover. At a given attitude (roll, pitch, yaw) the rotor speeds w_1..w_4
// and the pair tilts theta_1 = -theta_3, theta_2 = -theta_4 for which the rigid body at rest is in
// equilibrium: R_WB f_B = m g e_z and tau_B = 0, six equations in six unknowns, rotor reaction
// torques included. Theorems 1-2 of the paper balance forces only; docs/trim.md derives how far
// they are from this trim and what limits the set of attitudes that can be held (the envelope).
//
// Km > 0: the trim is unique on the branch connected to level hover (found by Powell's hybrid
// method from the theorems' guess, with continuation along the ray from level hover as fallback).
// Km = 0: the thrust split between the pairs is free; the trim returned is the one with four
// equal speeds (the theorems'), in closed form, marked unique = false.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

// The largest residual a trim may have, relative: |R_WB f_B - m g e_z| / (m g) and
// |tau_B| / (m g l). Evaluating the residual of an exact trim in double precision leaves about
// 10 eps ~ 2e-15 (four rotor terms and a rotation, each rounded); the solver reaches that in a
// few iterations except right at a fold of the trim family, where the Jacobian is singular and
// the last digits converge slowly. 1e-12 is three decades above the rounding floor and nine below
// anything physical (1e-12 m g is the weight of half a nanogram).
constexpr double kTrimResidualTolerance = 1e-12;

// Limits the trim must respect. Defaults: tilts strictly inside (-90, 90) deg (at 90 deg the
// thrust is horizontal; the model's domain), rotor speeds >= 0 (w^2 >= 0). The vehicle's
// rotor_speed_limits and tilt_limits_deg narrow them (trim_limits()).
struct TrimLimits {
  double tilt_min = -kTiltDomain;  // [rad] a tilt must be >= tilt_min and > -90 deg
  double tilt_max = kTiltDomain;   // [rad] a tilt must be <= tilt_max and < 90 deg
  double speed_min = 0.0;          // [rad/s] w_i >= speed_min (0: only w_i^2 >= 0)
  double speed_max = std::numeric_limits<double>::infinity();  // [rad/s] w_i <= speed_max
};

// The limits of `vehicle`: its rotor_speed_limits and tilt_limits_deg (actuator_params.hpp),
// within the defaults above.
TrimLimits trim_limits(const Vehicle& vehicle);

struct Trim {
  EulerAngles attitude;  // [rad] the attitude held (yaw does not affect the trim)
  ActuatorValues
      actuators;  // rotor speeds [rad/s] and tilts [rad], theta_3 = -theta_1, theta_4 = -theta_2
  Eigen::Vector3d residual_force_W{0, 0, 0};   // [N] R_WB f_B - m g e_z at `actuators`
  Eigen::Vector3d residual_torque_B{0, 0, 0};  // [N m] tau_B at `actuators`
  double relative_residual = 0.0;  // max(|residual_force_W| / (m g), |residual_torque_B| / (m g l))
  bool unique =
      true;  // false when Km = 0 (thrust split between the pairs free; equal speeds returned)
};

enum class TrimFailure {
  kNoEquilibrium,  // no force and torque balance at this attitude on the branch from level hover
  kTiltLimit,      // the equilibrium needs a tilt outside the limits
  kSpeedLimit,     // the equilibrium needs a rotor speed outside the limits (or w^2 < 0)
};

inline constexpr EnumNames<TrimFailure, 3> kTrimFailureNames = {{
    {TrimFailure::kNoEquilibrium, "no_equilibrium"},
    {TrimFailure::kTiltLimit, "tilt_limit"},
    {TrimFailure::kSpeedLimit, "speed_limit"},
}};
static_assert(lists_each_enumerator_in_order(kTrimFailureNames));

constexpr std::string_view trim_failure_name(TrimFailure failure) {
  return enum_name(kTrimFailureNames, failure);
}

struct TrimInfeasible {
  TrimFailure failure = TrimFailure::kNoEquilibrium;
  std::string reason;  // which balance cannot be met, or which limit binds, with the numbers
  // The attitude nearest to the request on the ray from level hover, (s roll, s pitch, yaw) with
  // the largest s in [0, 1) found to 1e-7, that can be held within the limits, and its trim;
  // nullopt if not even level hover can (e.g. speed_max below the level-hover speed).
  std::optional<Trim> nearest;
  std::string nearest_reason;  // what binds just beyond `nearest`
};

struct TrimResult {
  std::optional<Trim> trim;                  // set when the attitude can be held
  std::optional<TrimInfeasible> infeasible;  // set otherwise
};

// How finely an infeasible attitude's nearest holdable attitude is located: s along the ray from
// level hover to this resolution. A coarser value is cheaper (about log2(1 / resolution) solver
// runs at the boundary) when only feasibility is wanted, as in the envelope.
struct TrimSearch {
  double ray_resolution = 1e-7;  // [-] fraction of the requested roll and pitch
};

// The trim at `attitude` (|roll|, |pitch| < 90 deg) within `limits`.
TrimResult solve_trim(const Vehicle& vehicle, const EulerAngles& attitude,
                      const TrimLimits& limits = {}, const TrimSearch& search = {});

// Residual of the rest equilibrium at `attitude` for given actuators, evaluated with
// rotor_wrench_B: fills residual_force_W, residual_torque_B and relative_residual of a Trim.
Trim evaluate_trim(const Vehicle& vehicle, const EulerAngles& attitude,
                   const ActuatorValues& actuators);

}  // namespace tiltsim
