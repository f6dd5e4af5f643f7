// Trim with four independent tilts: the rest equilibrium at an attitude is the allocation
// (model/wrench_allocation.hpp) of the wrench f_B = R_WB^T (0, 0, m g), tau_B = 0 (no drag at rest)
// under the limits. Of the plane of equilibria (eight inputs, six equations) the one returned is
// the admissible point nearest the minimum-norm one (docs/control.md §1; docs/trim.md,
// "Independent tilts").
#pragma once

#include <optional>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/trim/trim.hpp"

namespace tiltsim {

// How the tilts of a trim are coupled: the parallel pairs of the paper (theta_3 = -theta_1,
// theta_4 = -theta_2; trim.hpp) or four independent tilts (this file).
enum class TiltCoupling { kPaired, kIndependent };

inline constexpr EnumNames<TiltCoupling, 2> kTiltCouplingNames = {{
    {TiltCoupling::kPaired, "paired"},
    {TiltCoupling::kIndependent, "independent"},
}};
static_assert(lists_each_enumerator_in_order(kTiltCouplingNames));

constexpr std::string_view tilt_coupling_name(TiltCoupling c) {
  return enum_name(kTiltCouplingNames, c);
}
std::optional<TiltCoupling> tilt_coupling_from_name(std::string_view name);

// The independent-tilt trim at `attitude` (|roll|, |pitch| < 90 deg) within `limits`: the
// allocation of the rest wrench, its residual evaluated with rotor_wrench_B (unique = false: the
// equilibria form a plane). When none is admissible: the limit that binds and the nearest attitude
// (s roll, s pitch, yaw) with the largest s in [0, 1] that can be held, by bisection on s to
// search.ray_resolution.
TrimResult solve_independent_trim(const Vehicle& vehicle, const EulerAngles& attitude,
                                  const TrimLimits& limits = {}, const TrimSearch& search = {});

// solve_trim (paired) or solve_independent_trim.
TrimResult solve_trim(const Vehicle& vehicle, const EulerAngles& attitude, const TrimLimits& limits,
                      const TrimSearch& search, TiltCoupling coupling);

}  // namespace tiltsim
