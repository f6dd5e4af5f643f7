// What the controller sees (docs/faults.md, "Feedback"): the state sampled at the controller's
// rate, `delay` steps late, with Gaussian noise and a gyro-bias random walk. The scenario's
// `feedback:` key; without it the controller sees the true state at every step, as before.
//
// With rate_hz = 1 / (N dt) the controller runs at steps k = 0, N, 2N, ... and its command is held
// for the N steps in between. At step k it sees the state of step k - d (d = delay_s / dt), and
// the initial state while k < d. Each controller sample is
//   p_m = p + s_p n_p,  v_m = v + s_v n_v,  R_m = R exp([s_a n_a]x)  (a body-frame rotation),
//   w_m = w + b + s_w n_w,  then  b <- b + s_b sqrt(N dt) n_b          (b(0) = 0)
// with n_* independent standard normal 3-vectors (core/random.hpp: the measurement noise from the
// stream kFeedbackNoise, the bias walk from kGyroBias, both of the scenario's seed). The bias
// walk's variance grows by s_b^2 per second whatever N dt is.
#pragma once

#include <cstdint>
#include <vector>

#include "tiltsim/core/random.hpp"
#include "tiltsim/core/state.hpp"

namespace tiltsim {

// Standard deviations (0: none), each per component.
struct FeedbackNoise {
  double position = 0.0;        // [m] s_p
  double velocity = 0.0;        // [m/s] s_v
  double attitude = 0.0;        // [rad] s_a, each component of the rotation vector
  double body_rate = 0.0;       // [rad/s] s_w
  double gyro_bias_rate = 0.0;  // [rad/s/sqrt(s)] s_b, the bias random walk
};

struct FeedbackSettings {
  double rate_hz = 0.0;  // [Hz] the controller's rate, 1 / (N dt); 0: every step
  double delay_s = 0.0;  // [s] a whole number of steps
  FeedbackNoise noise;
};

// N and d of a run; the loader has checked that both are whole numbers of steps.
long feedback_period_steps(const FeedbackSettings& settings, double dt);
long feedback_delay_steps(const FeedbackSettings& settings, double dt);

// The sensor stage: a ring buffer of the last d + 1 true states and the noise generators.
class Feedback {
 public:
  Feedback(const FeedbackSettings& settings, double dt, std::uint64_t seed, const State& initial);

  long period_steps() const { return period_; }
  long delay_steps() const { return delay_; }

  // Step k's true state; call once per step, k = 0, 1, 2, ...
  void push(const State& state);
  // True at the steps where the controller runs (k = 0, N, 2N, ...), k of the last push.
  bool controller_runs() const { return k_ % period_ == 0; }
  // The controller's sample at the last pushed step: the state of step max(k - d, 0) with noise.
  // Draws the noise (call once per controller step).
  const State& measure();
  // The last sample measure() returned (the initial state before the first).
  const State& measured() const { return measured_; }
  // The gyro bias in force [rad/s].
  const Eigen::Vector3d& gyro_bias() const { return bias_; }

 private:
  FeedbackNoise noise_;
  long period_;
  long delay_;
  double bias_step_;            // [rad/s] s_b sqrt(N dt)
  std::vector<State> history_;  // ring buffer, d + 1 states
  long k_ = -1;                 // the step of the last push
  State measured_;
  Eigen::Vector3d bias_{0, 0, 0};
  Random noise_random_;
  Random bias_random_;
};

}  // namespace tiltsim
