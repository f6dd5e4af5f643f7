#include "tiltsim/sim/feedback.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace tiltsim {
namespace {

// Whole steps in `seconds` (the loader has checked that it is one).
long whole_steps(double seconds, double dt) { return std::lround(seconds / dt); }

Eigen::Vector3d normal3(Random& random) {
  const double x = random.normal();
  const double y = random.normal();
  const double z = random.normal();
  return {x, y, z};
}

// exp([v]x) as a unit quaternion (the identity for v = 0).
Eigen::Quaterniond rotation_from_vector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (!(angle > 0.0)) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace

long feedback_period_steps(const FeedbackSettings& settings, double dt) {
  return settings.rate_hz > 0.0 ? std::max(1L, whole_steps(1.0 / settings.rate_hz, dt)) : 1L;
}

long feedback_delay_steps(const FeedbackSettings& settings, double dt) {
  return whole_steps(settings.delay_s, dt);
}

Feedback::Feedback(const FeedbackSettings& settings, double dt, std::uint64_t seed,
                   const State& initial)
    : noise_(settings.noise),
      period_(feedback_period_steps(settings, dt)),
      delay_(feedback_delay_steps(settings, dt)),
      bias_step_(settings.noise.gyro_bias_rate * std::sqrt(static_cast<double>(period_) * dt)),
      history_(static_cast<std::size_t>(delay_ + 1), initial),
      measured_(initial),
      noise_random_(seed, RandomStream::kFeedbackNoise),
      bias_random_(seed, RandomStream::kGyroBias) {}

void Feedback::push(const State& state) {
  ++k_;
  history_[static_cast<std::size_t>(k_ % (delay_ + 1))] = state;
}

const State& Feedback::measure() {
  // The slot of step k - d is the one step k + 1 would overwrite; before k = d it still holds the
  // initial state the buffer was filled with.
  measured_ = history_[static_cast<std::size_t>((k_ + 1) % (delay_ + 1))];
  // Always twelve draws, in this order, so that one sigma does not change another's noise.
  const Eigen::Vector3d n_p = normal3(noise_random_);
  const Eigen::Vector3d n_v = normal3(noise_random_);
  const Eigen::Vector3d n_a = normal3(noise_random_);
  const Eigen::Vector3d n_w = normal3(noise_random_);
  measured_.p_WB += noise_.position * n_p;
  measured_.v_WB += noise_.velocity * n_v;
  measured_.q_WB = measured_.q_WB * rotation_from_vector(noise_.attitude * n_a);
  measured_.w_WB_B += bias_ + noise_.body_rate * n_w;
  bias_ += bias_step_ * normal3(bias_random_);
  return measured_;
}

}  // namespace tiltsim
