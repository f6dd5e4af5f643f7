#include "tiltsim/model/wind.hpp"

#include <algorithm>
#include <cmath>

#include "tiltsim/core/frames.hpp"

namespace tiltsim {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

// g2(x) = (1/2) int_0^x u^2 e^-u du = 1 - e^-x (1 + x + x^2/2), the regularised lower incomplete
// gamma function P(3, x); below x = 1 as its series e^-x sum_{k>=3} x^k/k!, which has no
// cancellation (docs/model.md, Eq. (W9)).
double incomplete_gamma_3(double x) {
  if (x >= 1.0) return 1.0 - std::exp(-x) * (1.0 + x + 0.5 * x * x);
  double term = x * x * x / 6.0;
  double sum = 0.0;
  for (int k = 4; term > 1e-18 * sum; ++k) {
    sum += term;
    term *= x / k;
  }
  return std::exp(-x) * sum;
}

}  // namespace

Eigen::Vector3d gust_velocity(const Gust& gust, double t) {
  const double s = t - gust.t;
  if (!(s >= 0.0 && s <= gust.duration)) return Eigen::Vector3d::Zero();
  // Eq. (W3).
  return 0.5 * (1.0 - std::cos(2.0 * kPi * s / gust.duration)) * gust.amplitude;
}

DrydenSettings mil_f_8785c_low_altitude(double w20, double altitude) {
  // MIL-F-8785C 3.7.2.3 (Fig. 10, 11), h and L in ft; sigma in the unit of w20.
  const double h = std::clamp(altitude, kLowAltitudeMin, kLowAltitudeMax) / kFoot;  // [ft]
  const double d = 0.177 + 0.000823 * h;
  const double l_uv = h / std::pow(d, 1.2) * kFoot;  // [m] Eq. (W10)
  const double l_w = h * kFoot;                      // [m]
  const double sigma_w = 0.1 * w20;                  // [m/s] Eq. (W11)
  const double sigma_uv = sigma_w / std::pow(d, 0.4);
  DrydenSettings s;
  s.sigma = {sigma_uv, sigma_uv, sigma_w};
  s.length_scale = {l_uv, l_uv, l_w};
  return s;
}

double default_turbulence_airspeed(const Eigen::Vector3d& mean_W) {
  return std::max(mean_W.norm(), kMinTurbulenceAirspeed);
}

Eigen::Matrix3d turbulence_axes_W(const Eigen::Vector3d& mean_W) {
  const Eigen::Vector3d horizontal(mean_W.x(), mean_W.y(), 0.0);
  const double n = horizontal.norm();
  const Eigen::Vector3d u = n > 0.0 ? Eigen::Vector3d(horizontal / n) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d w = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R_WT;
  R_WT.col(0) = u;
  R_WT.col(1) = w.cross(u);
  R_WT.col(2) = w;
  return R_WT;
}

// ---- Dryden filters ------------------------------------------------------------------------

DrydenTurbulence::SecondOrder DrydenTurbulence::second_order(double sigma, double length,
                                                             double airspeed, double dt,
                                                             Random noise) {
  SecondOrder f(noise);
  const double omega = airspeed / length;  // [1/s] 1/T, Eq. (W7)
  const double e = std::exp(-omega * dt);
  // Eq. (W8): exp(A dt) = e^(-w dt) [[1 + w dt, dt], [-w^2 dt, 1 - w dt]].
  f.phi[0][0] = e * (1.0 + omega * dt);
  f.phi[0][1] = e * dt;
  f.phi[1][0] = -e * omega * omega * dt;
  f.phi[1][1] = e * (1.0 - omega * dt);
  f.c = kSqrt3 / omega;
  // Eq. (W9): Q = int_0^dt e^(As) B B^T e^(A^T s) ds, b^2 = sigma^2 w^3, x = 2 w dt.
  const double x = 2.0 * omega * dt;
  const double g2 = incomplete_gamma_3(x);
  const double ex = std::exp(-x);
  const double s2 = sigma * sigma;
  const double q11 = 0.25 * s2 * g2;
  const double q12 = 0.125 * s2 * omega * ex * x * x;
  const double q22 = 0.5 * s2 * omega * omega * (ex * x + 0.5 * g2);
  if (q11 > 0.0) {
    f.chol[0][0] = std::sqrt(q11);
    f.chol[1][0] = q12 / f.chol[0][0];
    f.chol[1][1] = std::sqrt(std::max(0.0, q22 - f.chol[1][0] * f.chol[1][0]));
  }
  // The stationary covariance P = diag(sigma^2/4, sigma^2 w^2/4), Eq. (W7).
  f.x[0] = 0.5 * sigma * f.noise.normal();
  f.x[1] = 0.5 * sigma * omega * f.noise.normal();
  return f;
}

void DrydenTurbulence::advance(SecondOrder& f) {
  const double n0 = f.noise.normal();
  const double n1 = f.noise.normal();
  const double x0 = f.phi[0][0] * f.x[0] + f.phi[0][1] * f.x[1] + f.chol[0][0] * n0;
  const double x1 =
      f.phi[1][0] * f.x[0] + f.phi[1][1] * f.x[1] + f.chol[1][0] * n0 + f.chol[1][1] * n1;
  f.x[0] = x0;
  f.x[1] = x1;
}

DrydenTurbulence::DrydenTurbulence(const DrydenSettings& s, double dt, std::uint64_t seed)
    : noise_u_(seed, RandomStream::kTurbulence, 0),
      v_(second_order(s.sigma.y(), s.length_scale.y(), s.airspeed, dt,
                      Random(seed, RandomStream::kTurbulence, 1))),
      w_(second_order(s.sigma.z(), s.length_scale.z(), s.airspeed, dt,
                      Random(seed, RandomStream::kTurbulence, 2))) {
  // Eq. (W6): a = exp(-V dt / L), x <- a x + sigma sqrt(1 - a^2) eta.
  const double r = s.airspeed * dt / s.length_scale.x();
  a_u_ = std::exp(-r);
  b_u_ = s.sigma.x() * std::sqrt(-std::expm1(-2.0 * r));
  u_ = s.sigma.x() * noise_u_.normal();  // stationary start
}

void DrydenTurbulence::advance() {
  u_ = a_u_ * u_ + b_u_ * noise_u_.normal();
  advance(v_);
  advance(w_);
}

// ---- the wind ------------------------------------------------------------------------------

WindField::WindField(const WindSettings& settings, double dt, std::uint64_t seed)
    : mean_(settings.mean), gusts_(settings.gusts), R_WT_(turbulence_axes_W(settings.mean)) {
  if (settings.turbulence) turbulence_.emplace(*settings.turbulence, dt, seed);
}

Eigen::Vector3d WindField::sample(double t) const {
  Eigen::Vector3d v = mean_;  // Eq. (W1)
  for (const Gust& g : gusts_) v += gust_velocity(g, t);
  if (turbulence_) v += R_WT_ * turbulence_->velocity_T();
  return v;
}

}  // namespace tiltsim
