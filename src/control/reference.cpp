#include "tiltsim/control/reference.hpp"

#include <algorithm>
#include <utility>

namespace tiltsim {
namespace {

// Index of the last entry whose t <= `t`, or -1 when `t` precedes the first.
template <class Entry>
long last_at_or_before(const std::vector<Entry>& entries, double t) {
  const auto it = std::upper_bound(entries.begin(), entries.end(), t,
                                   [](double time, const Entry& e) { return time < e.t; });
  return static_cast<long>(it - entries.begin()) - 1;
}

}  // namespace

Reference::Reference(std::vector<Waypoint> waypoints, std::vector<AttitudeKey> attitude)
    : waypoints_(std::move(waypoints)), attitude_(std::move(attitude)) {}

ReferenceSample Reference::at(double t) const {
  ReferenceSample r;
  if (!waypoints_.empty()) {
    const long i = last_at_or_before(waypoints_, t);
    if (i < 0) {
      r.p = waypoints_.front().position;
    } else if (i + 1 >= static_cast<long>(waypoints_.size())) {
      r.p = waypoints_.back().position;
    } else {
      // Minimum-jerk, rest to rest (docs/model.md Eq. (M16)):
      // s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = (t - t0) / T.
      const Waypoint& a = waypoints_[static_cast<std::size_t>(i)];
      const Waypoint& b = waypoints_[static_cast<std::size_t>(i + 1)];
      const double T = b.t - a.t;
      const double tau = (t - a.t) / T;
      const double tau2 = tau * tau, tau3 = tau2 * tau;
      const double s = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
      const double s_dot = tau2 * (30.0 - 60.0 * tau + 30.0 * tau2) / T;
      const double s_ddot = tau * (60.0 - 180.0 * tau + 120.0 * tau2) / (T * T);
      const Eigen::Vector3d delta = b.position - a.position;
      r.p = a.position + s * delta;
      r.v = s_dot * delta;
      r.a = s_ddot * delta;
    }
  }
  if (!attitude_.empty()) {
    const long i = last_at_or_before(attitude_, t);
    if (i < 0) {
      r.attitude = attitude_.front().attitude;
    } else if (i + 1 >= static_cast<long>(attitude_.size())) {
      r.attitude = attitude_.back().attitude;
    } else {
      const AttitudeKey& a = attitude_[static_cast<std::size_t>(i)];
      const AttitudeKey& b = attitude_[static_cast<std::size_t>(i + 1)];
      const double T = b.t - a.t;
      const double u = (t - a.t) / T;
      auto lerp = [u](double x0, double x1) { return x0 + u * (x1 - x0); };
      r.attitude = {lerp(a.attitude.roll, b.attitude.roll),
                    lerp(a.attitude.pitch, b.attitude.pitch), lerp(a.attitude.yaw, b.attitude.yaw)};
      r.attitude_rate = {(b.attitude.roll - a.attitude.roll) / T,
                         (b.attitude.pitch - a.attitude.pitch) / T,
                         (b.attitude.yaw - a.attitude.yaw) / T};
    }
  }
  return r;
}

}  // namespace tiltsim
