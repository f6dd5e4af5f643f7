// Wind and turbulence against their references (docs/model.md, "Wind and turbulence"):
// - the Dryden filters' sample variance against sigma^2 and their autocorrelation against the
//   Dryden forms R_u = sigma^2 e^(-V tau/L), R_v,w = sigma^2 (1 - V tau/2L) e^(-V tau/L), at
//   dt = 1 ms and 5 ms (Eq. (W5));
// - a mean wind with linear drag, open loop at hover thrust: v = W (1 - e^(-C t/m)) (Eq. (W2)).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/model/wind.hpp"
#include "tiltsim/sim/simulation.hpp"

using namespace tiltsim;

namespace {

struct ComponentStats {
  double variance = 0.0;    // [m^2/s^2] sample variance
  std::vector<double> rho;  // autocorrelation at each lag
};

// Runs the filters for `duration` [s] at `dt` and estimates, per component, the sample variance
// and the autocorrelation at `lags` [s] (online, with a ring buffer of the last values).
std::vector<ComponentStats> dryden_statistics(const DrydenSettings& settings, double dt,
                                              double duration, const std::vector<double>& lags,
                                              std::uint64_t seed) {
  DrydenTurbulence turbulence(settings, dt, seed);
  const long steps = std::lround(duration / dt);
  std::vector<long> lag_steps;
  long max_lag = 0;
  for (const double lag : lags) {
    lag_steps.push_back(std::lround(lag / dt));
    max_lag = std::max(max_lag, lag_steps.back());
  }
  const std::size_t ring_size = static_cast<std::size_t>(max_lag) + 1;
  std::vector<std::vector<double>> ring(3, std::vector<double>(ring_size, 0.0));
  std::vector<double> sum(3, 0.0), sum_sq(3, 0.0);
  std::vector<std::vector<double>> sum_lag(3, std::vector<double>(lags.size(), 0.0));
  for (long k = 0; k < steps; ++k) {
    const Eigen::Vector3d x = turbulence.velocity_T();
    const std::size_t slot = static_cast<std::size_t>(k % static_cast<long>(ring_size));
    for (int c = 0; c < 3; ++c) {
      sum[c] += x[c];
      sum_sq[c] += x[c] * x[c];
      for (std::size_t j = 0; j < lags.size(); ++j) {
        if (k >= lag_steps[j]) {
          const std::size_t back =
              static_cast<std::size_t>((k - lag_steps[j]) % static_cast<long>(ring_size));
          sum_lag[c][j] += x[c] * ring[c][back];
        }
      }
      ring[c][slot] = x[c];
    }
    turbulence.advance();
  }
  std::vector<ComponentStats> stats(3);
  const double n = static_cast<double>(steps);
  for (int c = 0; c < 3; ++c) {
    const double mean = sum[c] / n;
    stats[c].variance = sum_sq[c] / n - mean * mean;
    for (std::size_t j = 0; j < lags.size(); ++j) {
      const double pairs = static_cast<double>(steps - lag_steps[j]);
      stats[c].rho.push_back((sum_lag[c][j] / pairs - mean * mean) / stats[c].variance);
    }
  }
  return stats;
}

// 8000 s of turbulence with T = L/V of 1, 0.5 and 0.3 s: the sample variance has a relative
// standard error of sqrt(2 int rho^2 / duration) <= 1.6 % (u), the autocorrelation about
// sqrt(T / duration) = 0.011; the bounds (10 %, 0.05) are over 4 standard errors.
void check_dryden(double dt) {
  DrydenSettings s;
  s.sigma = {1.2, 0.8, 0.5};
  s.length_scale = {5.0, 2.5, 1.5};
  s.airspeed = 5.0;
  const double duration = 8000.0;
  std::vector<double> lags;
  for (int c = 0; c < 3; ++c) lags.push_back(s.length_scale[c] / s.airspeed);        // tau = L/V
  for (int c = 1; c < 3; ++c) lags.push_back(2.0 * s.length_scale[c] / s.airspeed);  // 2L/V
  const std::vector<ComponentStats> stats = dryden_statistics(s, dt, duration, lags, 7);
  const char* names[] = {"u", "v", "w"};
  for (int c = 0; c < 3; ++c) {
    const double sigma2 = s.sigma[c] * s.sigma[c];
    INFO("dt " << dt << " s, " << names[c] << ": variance " << stats[c].variance << " (sigma^2 "
               << sigma2 << "), ratio " << stats[c].variance / sigma2);
    CHECK(std::abs(stats[c].variance / sigma2 - 1.0) < 0.10);
  }
  // u at tau = L/V: e^-1.
  INFO("dt " << dt << " s: rho_u(L/V) = " << stats[0].rho[0] << " (e^-1 = " << std::exp(-1.0)
             << ")");
  CHECK(std::abs(stats[0].rho[0] - std::exp(-1.0)) < 0.05);
  // v and w at tau = L/V: (1 - 1/2) e^-1; at tau = 2L/V: 0.
  for (int c = 1; c < 3; ++c) {
    const double at_l = stats[c].rho[static_cast<std::size_t>(c)];
    const double at_2l = stats[c].rho[static_cast<std::size_t>(c + 2)];
    INFO("dt " << dt << " s, " << names[c] << ": rho(L/V) = " << at_l
               << " (0.5 e^-1 = " << 0.5 * std::exp(-1.0) << "), rho(2L/V) = " << at_2l << " (0)");
    CHECK(std::abs(at_l - 0.5 * std::exp(-1.0)) < 0.05);
    CHECK(std::abs(at_2l) < 0.05);
  }
}

// Collects the velocity of every sample.
struct VelocitySink : SampleSink {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3d> wind;
  void write(const Sample& s) override {
    t.push_back(s.t);
    v.push_back(s.state->v_WB);
    wind.push_back(s.wind_W != nullptr ? *s.wind_W : Eigen::Vector3d::Constant(NAN));
  }
};

}  // namespace

TEST_CASE("Dryden turbulence at dt = 1 ms: variance sigma^2, the Dryden autocorrelation",
          "[verification]") {
  check_dryden(0.001);
}

TEST_CASE("Dryden turbulence at dt = 5 ms: the same variance and autocorrelation",
          "[verification]") {
  check_dryden(0.005);
}

TEST_CASE("the same seed gives the same turbulence, another seed another", "[verification]") {
  DrydenSettings s;
  s.sigma = {1, 1, 1};
  DrydenTurbulence a(s, 0.001, 3), b(s, 0.001, 3), c(s, 0.001, 4);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    REQUIRE(a.velocity_T() == b.velocity_T());
    differs = differs || a.velocity_T() != c.velocity_T();
    a.advance();
    b.advance();
    c.advance();
  }
  CHECK(differs);
}

TEST_CASE("mean wind and linear drag at hover thrust: v = W (1 - exp(-C t / m)) with RK4",
          "[verification]") {
  // Hover speeds w_h = sqrt(m g / 4 Kf) for configs/vehicle.yaml's m and Kf; level, untilted.
  const double m = 0.468, g = 9.81, kf = 2.98e-6;
  const double w_h = std::sqrt(m * g / (4.0 * kf));
  const std::string speeds = std::to_string(w_h);
  const Scenario scenario = load_scenario_text(
      R"(vehicle:
  mass: 0.468
  gravity: 9.81
  arm_length: 0.225
  inertia: [4.856e-3, 4.856e-3, 8.801e-3]
  thrust_coefficient: 2.98e-6
  torque_coefficient: 1.14e-7
  linear_drag: [0.25, 0.4, 0.3]
sim: {dt: 0.001, duration: 5.0, integrator: rk4, ground: false}
initial: {position: [0, 0, 1]}
environment: {wind: {mean: [3.0, -2.0, 0.0]}}
open_loop:
  - {t: 0.0, rotor_speeds: [)" +
          speeds + ", " + speeds + ", " + speeds + ", " + speeds +
          R"(], tilt_deg: [0, 0, 0, 0]}
)",
      std::string(TILTSIM_SOURCE_DIR) + "/scenarios/t.yaml");
  VelocitySink sink;
  const RunResult r = simulate(scenario, sink);
  REQUIRE_FALSE(r.failure);
  // The thrust of to_string's w_h differs from m g by its rounding (6 digits): a constant a_z.
  const double w = std::stod(speeds);
  const double a_z = (4.0 * kf * w * w - m * g) / m;
  double max_error = 0.0;
  for (std::size_t k = 0; k < sink.t.size(); ++k) {
    const double t = sink.t[k];
    const Eigen::Vector3d expected(3.0 * (1.0 - std::exp(-0.25 * t / m)),
                                   -2.0 * (1.0 - std::exp(-0.4 * t / m)),
                                   a_z * m / 0.3 * (1.0 - std::exp(-0.3 * t / m)));
    max_error = std::max(max_error, (sink.v[k] - expected).cwiseAbs().maxCoeff());
    REQUIRE(sink.wind[k] == Eigen::Vector3d(3.0, -2.0, 0.0));
  }
  INFO("max |v - W (1 - exp(-C t/m))| = " << max_error << " m/s");
  CHECK(max_error < 1e-9);
  CHECK(r.max_wind_speed == std::sqrt(13.0));
}
