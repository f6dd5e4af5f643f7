// The wind of a run (scenario key environment.wind), docs/model.md, "Wind and turbulence":
//   v_wind_W(t) = mean + sum of the gusts at t + R_WT (u, v, w) of the Dryden turbulence,
// Eq. (W1). The vehicle's drag acts on its velocity relative to that air (rigid_body.hpp, Eq.
// (W2)).
//
// Gusts, Eq. (W3): the full (up and down) 1 - cos gust,
//   v = (A/2) (1 - cos(2 pi (t - t0) / d))  for t0 <= t <= t0 + d, zero outside,
// peak A at t0 + d/2: MIL-F-8785C, 3.7.4 (Fig. 13) ramps v = (V_m/2)(1 - cos(pi x/d_m)) over the
// gust length d_m and holds V_m; the gust here is that ramp over d_m = d/2 followed by its mirror
// image, in time rather than in distance x.
//
// Turbulence, Eq. (W4)-(W9): the Dryden form of MIL-F-8785C, 3.7.2.1: u through a first-order, v
// and w through second-order shaping filters fed with white noise, advanced once per step by their
// exact discretisation (the discrete covariance is the integral of the continuous one), so the
// stationary variance and spectrum do not depend on dt; the filters start in their stationary
// distribution. The frozen-turbulence speed V is fixed for the run (DrydenSettings::airspeed).
// The turbulence axes T: u along the horizontal mean wind (world x when it has none), v = z x u,
// w = world z (up).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/random.hpp"

namespace tiltsim {

enum class TurbulenceModel {
  kDryden,  // MIL-F-8785C Dryden form, Eq. (W4)-(W9)
};

inline constexpr EnumNames<TurbulenceModel, 1> kTurbulenceModelNames = {{
    {TurbulenceModel::kDryden, "dryden"},
}};
static_assert(lists_each_enumerator_in_order(kTurbulenceModelNames));

// One 1 - cos gust, Eq. (W3).
struct Gust {
  double t = 0.0;                                       // [s] start t0
  double duration = 0.0;                                // [s] d > 0, the whole gust
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  // [m/s] A, peak, world frame
};

// The gust's velocity at `t` [m/s], world frame, Eq. (W3).
Eigen::Vector3d gust_velocity(const Gust& gust, double t);

// The Dryden turbulence's intensities and scale lengths, components (u, v, w) in the turbulence
// axes T.
struct DrydenSettings {
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();         // [m/s] sigma_u, sigma_v, sigma_w
  Eigen::Vector3d length_scale = Eigen::Vector3d::Ones();  // [m] L_u, L_v, L_w (> 0)
  double airspeed = 1.0;  // [m/s] V of the frozen-turbulence hypothesis (> 0)
};

// MIL-F-8785C's low-altitude altitude range, 3.7.2.3: 10 ft <= h <= 1000 ft, in metres.
constexpr double kFoot = 0.3048;                    // [m]
constexpr double kLowAltitudeMin = 10.0 * kFoot;    // [m]
constexpr double kLowAltitudeMax = 1000.0 * kFoot;  // [m]
// The least V of the frozen-turbulence hypothesis when it defaults to the mean wind speed.
constexpr double kMinTurbulenceAirspeed = 1.0;  // [m/s]

// MIL-F-8785C low-altitude intensities and scale lengths, Eq. (W10)-(W11), from the wind speed
// at 20 ft `w20` [m/s] and the altitude `altitude` [m] clamped into [kLowAltitudeMin,
// kLowAltitudeMax]; the formulas take h in ft, the result is in m and m/s. airspeed left at 1.
DrydenSettings mil_f_8785c_low_altitude(double w20, double altitude);

// The V used when the scenario gives none: the mean wind speed, at least kMinTurbulenceAirspeed.
double default_turbulence_airspeed(const Eigen::Vector3d& mean_W);

struct WindSettings {
  bool enabled = false;                            // environment.wind is given
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // [m/s] world frame
  std::vector<Gust> gusts;
  std::optional<DrydenSettings> turbulence;
};

// R_WT: the turbulence axes (u, v, w) in W, from the mean wind (see above).
Eigen::Matrix3d turbulence_axes_W(const Eigen::Vector3d& mean_W);

// The exact discrete Dryden filters (u first order, v and w second order), Eq. (W6)-(W9).
class DrydenTurbulence {
 public:
  // Filters for steps of `dt` [s], noise from the stream (seed, kTurbulence), one substream per
  // component; the state drawn from the stationary distribution.
  DrydenTurbulence(const DrydenSettings& settings, double dt, std::uint64_t seed);

  // (u, v, w) now [m/s], turbulence axes.
  Eigen::Vector3d velocity_T() const {
    return {u_, v_.x[0] + v_.c * v_.x[1], w_.x[0] + w_.c * w_.x[1]};
  }
  void advance();  // one step of dt

 private:
  // The second-order filter in the states (x1, x2 = x1'), y = x1 + c x2, Eq. (W7)-(W9).
  struct SecondOrder {
    double phi[2][2] = {{0, 0}, {0, 0}};   // exp(A dt)
    double chol[2][2] = {{0, 0}, {0, 0}};  // lower Cholesky factor of the step covariance Q
    double c = 0.0;                        // [s] sqrt(3) L / V
    double x[2] = {0, 0};
    Random noise;
    explicit SecondOrder(Random r) : noise(r) {}
  };
  static SecondOrder second_order(double sigma, double length, double airspeed, double dt,
                                  Random noise);
  static void advance(SecondOrder& f);

  double a_u_ = 0.0;  // exp(-V dt / L_u)
  double b_u_ = 0.0;  // [m/s] sigma_u sqrt(1 - a_u^2)
  double u_ = 0.0;    // [m/s]
  Random noise_u_;
  SecondOrder v_;
  SecondOrder w_;
};

// The wind over a run: sample(t) at each step, advance() after it. The wind of a step is
// sample(t) at the step's start, held over the step.
class WindField {
 public:
  WindField(const WindSettings& settings, double dt, std::uint64_t seed);

  Eigen::Vector3d sample(double t) const;  // v_wind_W [m/s], Eq. (W1)
  void advance() {
    if (turbulence_) turbulence_->advance();
  }

 private:
  Eigen::Vector3d mean_;
  std::vector<Gust> gusts_;
  Eigen::Matrix3d R_WT_;
  std::optional<DrydenTurbulence> turbulence_;
};

}  // namespace tiltsim
