// Actuator responses: first-order motor and servo lags against 1 - exp(-t/tau), the servo slew
// limit against the ramp, a lag behind a slew limit against ramp-then-exponential, and a
// rotor-speed limit.
#include <catch2/catch.hpp>
#include <cmath>

#include "tiltsim/core/frames.hpp"
#include "verification_cases.hpp"

using namespace tiltsim;
using namespace tiltsim::verification;

namespace {
// Largest gap between a discrete lag with per-step factor R and the exponential, as a fraction
// of the step: RK4's R - e^-z ~ z^5/120 gives max_k k (z^5/120) e^-kz = z^4 / (120 e); Euler's
// R - e^-z ~ -z^2/2 gives z / (2 e). Both to leading order in z = dt / tau.
double rk4_lag_bound(double z) { return std::pow(z, 4) / (120.0 * std::exp(1.0)); }
double euler_lag_bound(double z) { return z / (2.0 * std::exp(1.0)); }
}  // namespace

TEST_CASE("motor lag step response follows 600 (1 - exp(-t/tau))", "[verification]") {
  const double dt = 1e-3, z = dt / 0.02;
  const Response rk4 = motor_step(Integrator::kRk4, dt);
  INFO("RK4 max error " << rk4.max_error << " rad/s (bound " << 600 * rk4_lag_bound(z) << ")");
  CHECK(rk4.max_error < 1.1 * 600.0 * rk4_lag_bound(z));  // 10 %: the next order, ~z
  const Response euler = motor_step(Integrator::kEuler, dt);
  // Euler is exactly its discrete lag 600 (1 - (1 - dt/tau)^k), to rounding (k eps 600).
  CHECK(euler.max_discrete_error < 1e-11);
  CHECK(euler.max_error == Approx(600.0 * euler_lag_bound(z)).epsilon(1.5 * z));
}

TEST_CASE("rotor-speed limit: a 1500 rad/s command settles at the 1200 rad/s limit",
          "[verification]") {
  const double dt = 1e-3, z = dt / 0.02;
  const Response r = motor_step(Integrator::kRk4, dt, 1200.0);
  CHECK(r.max_error < 1.1 * 1200.0 * rk4_lag_bound(z));  // against 1200 (1 - exp(-t/tau))
  CHECK(r.final_value <= 1200.0);
  CHECK(r.final_value == Approx(1200.0).epsilon(1e-6));  // 0.3 s = 15 tau: e^-15 = 3e-7
}

TEST_CASE("servo lag step response follows 20 (1 - exp(-t/tau)) deg", "[verification]") {
  const double dt = 1e-3, z = dt / 0.03;
  const Response rk4 = servo_step(Integrator::kRk4, dt);
  CHECK(rk4.max_error < 1.1 * 20.0 * rk4_lag_bound(z));
  const Response euler = servo_step(Integrator::kEuler, dt);
  CHECK(euler.max_discrete_error < 1e-12);
  CHECK(euler.max_error == Approx(20.0 * euler_lag_bound(z)).epsilon(1.5 * z));
}

TEST_CASE("servo slew limit: the tilt follows the 100 deg/s ramp exactly", "[verification]") {
  for (Integrator integrator : {Integrator::kEuler, Integrator::kRk4}) {
    const Response r = servo_ramp(integrator, 1e-3);
    // A held slope is integrated exactly by both methods; k additions of 0.1 deg: k eps 30.
    CHECK(r.max_error < 1e-12);
    CHECK(r.final_value == rad_to_deg(deg_to_rad(30.0)));  // lands on the command exactly
  }
}

TEST_CASE("servo lag behind a slew limit: ramp at 300 deg/s to 21 deg, then the lag",
          "[verification]") {
  const Response rk4 = servo_ramp_then_lag(Integrator::kRk4, 1e-3);
  // The switch from the limit to the lag is a kink in theta_dot: RK4 loses order in that one
  // step (local error ~ rate dt^2 ~ 3e-4 deg would be the worst case); measured 3.5e-8 deg.
  CHECK(rk4.max_error < 1e-4);
  const Response fine = servo_ramp_then_lag(Integrator::kEuler, 5e-4);
  const Response coarse = servo_ramp_then_lag(Integrator::kEuler, 1e-3);
  CHECK(coarse.max_error / fine.max_error == Approx(2.0).epsilon(0.05));  // first order
}
