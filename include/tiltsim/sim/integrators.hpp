// Fixed-step integrators. They own the attitude update: integrate() adds a scaled derivative to a
// state and renormalises the quaternion; both methods use it for every stage.
#pragma once

#include <optional>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {

enum class Integrator {
  kEuler,  // explicit forward Euler, the paper's method (Sec. IV-A)
  kRk4,    // classical fourth-order Runge-Kutta
};

inline constexpr EnumNames<Integrator, 2> kIntegratorNames = {{
    {Integrator::kEuler, "euler"},
    {Integrator::kRk4, "rk4"},
}};
static_assert(lists_each_enumerator_in_order(kIntegratorNames));

constexpr std::optional<Integrator> integrator_from_name(std::string_view name) {
  return enum_from_name(kIntegratorNames, name);
}
constexpr std::string_view integrator_name(Integrator integrator) {
  return enum_name(kIntegratorNames, integrator);
}

// x + h * dx, with the quaternion renormalised to unit length.
State integrate(const State& x, const StateDot& dx, double h);

// Weighted sum of derivatives, used by RK4: (k1 + 2 k2 + 2 k3 + k4) / 6.
StateDot rk4_combine(const StateDot& k1, const StateDot& k2, const StateDot& k3,
                     const StateDot& k4);

// Advances `x` by one step `dt`; `f(state)` returns the derivative with the actuators held
// (zero-order hold over the step).
template <class DerivativeFn>
State step(Integrator integrator, const State& x, double dt, const DerivativeFn& f) {
  switch (integrator) {
    case Integrator::kRk4: {
      const StateDot k1 = f(x);
      const StateDot k2 = f(integrate(x, k1, 0.5 * dt));
      const StateDot k3 = f(integrate(x, k2, 0.5 * dt));
      const StateDot k4 = f(integrate(x, k3, dt));
      return integrate(x, rk4_combine(k1, k2, k3, k4), dt);
    }
    case Integrator::kEuler:
      return integrate(x, f(x), dt);
  }
  unreachable();
}

}  // namespace tiltsim
