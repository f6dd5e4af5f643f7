// Hover operating point: the rotor speeds and tilts about which the controller acts for a given
// hover-attitude reference. `theorem` is the paper's Theorems 1-2, Eq. (14) and Eq. (21); `trim`
// is the exact equilibrium of trim.hpp, precomputed along the schedule (trim_schedule.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"

namespace tiltsim {

enum class HoverMode {
  kTheorem,  // Theorems 1-2: equal speeds (Eq. (14)), pair tilts twice the attitude (Eq. (21))
  kTrim,     // the exact trim at the reference attitude, rotor reaction torques included
};

inline constexpr EnumNames<HoverMode, 2> kHoverModeNames = {{
    {HoverMode::kTheorem, "theorem"},
    {HoverMode::kTrim, "trim"},
}};
static_assert(lists_each_enumerator_in_order(kHoverModeNames));

constexpr std::optional<HoverMode> hover_mode_from_name(std::string_view name) {
  return enum_from_name(kHoverModeNames, name);
}
constexpr std::string_view hover_mode_name(HoverMode mode) {
  return enum_name(kHoverModeNames, mode);
}

// Theorem 1-2 hover at `attitude` (roll and pitch used; yaw is free):
// tilts theta_1 = 2 phi_h, theta_2 = 2 theta_h (theta_3 = -theta_1, theta_4 = -theta_2) and equal
// speeds w_h = sqrt(m g / (4 Kf c)), where c = e_z . R_WB(attitude) (sum a_i)/4 is the vertical
// component of the mean thrust axis; with roll or pitch zero, c = cos(theta_i/2): Eq. (14) exactly.
// docs/model.md, Eq. (M12).
ActuatorValues theorem_hover(const Vehicle& vehicle, const EulerAngles& attitude);

}  // namespace tiltsim
