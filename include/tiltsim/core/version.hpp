#pragma once

namespace tiltsim {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace tiltsim
