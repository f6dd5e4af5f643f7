// Ends a function after a switch that returns from a case for every enumerator of its enum: with
// no default case, -Wswitch names a missing one, and this says control cannot reach the end (a
// value outside the enum is a bug: the program stops instead of returning something arbitrary).
#pragma once

#include <cstdlib>

namespace tiltsim {

[[noreturn]] inline void unreachable() { std::abort(); }

}  // namespace tiltsim
