#include "tiltsim/sim/step_warnings.hpp"

#include <fmt/format.h>

#include <cmath>

namespace tiltsim {
namespace {

// The stability function R(z) of the integrator applied to x_dot = -x / tau with z = dt / tau:
// one step multiplies the lag's error by R.
double lag_step_factor(Integrator integrator, double z) {
  if (integrator == Integrator::kRk4)
    return 1.0 - z + z * z / 2.0 - z * z * z / 6.0 + z * z * z * z / 24.0;
  return 1.0 - z;
}

void warn_for(std::vector<std::string>& out, const char* key, double tau, double dt,
              Integrator integrator) {
  if (!(tau > 0.0)) return;
  const bool rk4 = integrator == Integrator::kRk4;
  const double unstable = rk4 ? 2.785 : 2.0;  // |R(dt / tau)| > 1 past this dt / tau
  const double inaccurate = rk4 ? 1.0 : 0.2;
  const char* name = rk4 ? "RK4" : "forward Euler";
  const double z = dt / tau;
  if (z <= inaccurate) return;
  const double factor = lag_step_factor(integrator, z);
  if (z > unstable) {
    out.push_back(fmt::format(
        "{} = {} s with dt = {} s: {} is unstable for this lag past dt > {} tau = {} s (each step "
        "multiplies the lag's error by {:.3g}); use dt <= {} s",
        key, tau, dt, name, unstable, unstable * tau, factor, inaccurate * tau));
    return;
  }
  // The discrete lag decays by `factor` per step; its time constant is -dt / ln(factor).
  const std::string effective =
      factor > 0.0
          ? fmt::format("its discrete time constant is {:.3g} s, {:+.0f} %", -dt / std::log(factor),
                        100.0 * (-z / std::log(factor) - 1.0))
          : fmt::format("its discrete response oscillates (factor {:.3g} per step)", factor);
  out.push_back(
      fmt::format("{} = {} s with dt = {} s: {} is inaccurate for this lag past dt > {} "
                  "tau = {} s ({}); use dt <= {} s",
                  key, tau, dt, name, inaccurate, inaccurate * tau, effective, inaccurate * tau));
}

}  // namespace

std::vector<std::string> actuator_step_warnings(const ActuatorParams& p, double dt,
                                                Integrator integrator) {
  std::vector<std::string> out;
  warn_for(out, "motor_time_constant", p.motor_time_constant, dt, integrator);
  warn_for(out, "servo_time_constant", p.servo_time_constant, dt, integrator);
  return out;
}

}  // namespace tiltsim
