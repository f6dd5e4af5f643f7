#include "control/feedforward_memo.hpp"

#include <cstring>

#include "tiltsim/control/operating_point.hpp"

namespace tiltsim {
namespace {

bool same_bits(const double* a, const double* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

bool same_bits(const EulerAngles& a, const EulerAngles& b) {
  const double x[] = {a.roll, a.pitch, a.yaw};
  const double y[] = {b.roll, b.pitch, b.yaw};
  return same_bits(x, y, 3);
}

bool same_bits(const ActuatorValues& a, const ActuatorValues& b) {
  return same_bits(a.rotor_speeds.data(), b.rotor_speeds.data(), kNumRotors) &&
         same_bits(a.tilts.data(), b.tilts.data(), kNumRotors);
}

}  // namespace

const ActuatorValues& TheoremHoverMemo::get(const Vehicle& vehicle, const EulerAngles& attitude) {
  if (!valid_ || !same_bits(attitude, attitude_)) {
    hover_ = theorem_hover(vehicle, attitude);
    attitude_ = attitude;
    valid_ = true;
  }
  return hover_;
}

const ControllerFeedforward& FeedforwardMemo::get(const Vehicle& vehicle,
                                                  const ReferenceSample& reference,
                                                  const ActuatorValues& hover) {
  if (!valid_ || !same_bits(reference.attitude, attitude_) ||
      !same_bits(reference.attitude_rate, attitude_rate_) || !same_bits(hover, hover_)) {
    feedforward_ = controller_feedforward(vehicle, reference, hover);
    attitude_ = reference.attitude;
    attitude_rate_ = reference.attitude_rate;
    hover_ = hover;
    valid_ = true;
  }
  return feedforward_;
}

}  // namespace tiltsim
