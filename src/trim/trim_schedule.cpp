#include "tiltsim/trim/trim_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <mutex>
#include <type_traits>

namespace tiltsim {
namespace {

EulerAngles lerp(const EulerAngles& a, const EulerAngles& b, double u) {
  // As Reference::at interpolates the hover-attitude schedule.
  return {a.roll + u * (b.roll - a.roll), a.pitch + u * (b.pitch - a.pitch),
          a.yaw + u * (b.yaw - a.yaw)};
}

ActuatorValues lerp(const ActuatorValues& a, const ActuatorValues& b, double u) {
  return {a.rotor_speeds + u * (b.rotor_speeds - a.rotor_speeds),
          a.tilts + u * (b.tilts - a.tilts)};
}

std::string deg(double rad) { return fmt::format("{:.6g}", rad_to_deg(rad)); }

// The trim at `attitude`, or TrimScheduleError located at attitude entry `key_index`.
Trim trim_or_throw(const Vehicle& vehicle, const EulerAngles& attitude, const TrimLimits& limits,
                   double t, std::size_t key_index, bool at_key) {
  TrimResult result = solve_trim(vehicle, attitude, limits);
  if (result.trim) return *result.trim;
  const TrimInfeasible& why = *result.infeasible;
  std::string message = fmt::format(
      "no trim at roll {} deg, pitch {} deg ({}), needed by controller.hover = trim: {}",
      deg(attitude.roll), deg(attitude.pitch),
      at_key ? fmt::format("this entry, t = {} s", t)
             : fmt::format("t = {} s, on the ramp from attitude entry {} to this one", t,
                           key_index - 1),
      why.reason);
  if (why.nearest) {
    message += fmt::format("; the nearest attitude that can be held is roll {} deg, pitch {} deg",
                           deg(why.nearest->attitude.roll), deg(why.nearest->attitude.pitch));
  } else {
    message += "; " + why.nearest_reason;
  }
  throw TrimScheduleError(key_index, message);
}

// The larger of roll and pitch change from key a to key b [rad].
double span(const AttitudeKey& a, const AttitudeKey& b) {
  return std::max(std::abs(b.attitude.roll - a.attitude.roll),
                  std::abs(b.attitude.pitch - a.attitude.pitch));
}

// Intervals of a segment of `span` [rad] at node spacing `spacing` [rad]: at least one.
long intervals_for(double span, double spacing) {
  return std::max(1L, static_cast<long>(std::ceil(span / spacing)));
}

// The node spacing: `max_spacing`, or, when that would put more than kTrimScheduleNodeBudget
// nodes between the keys, the spacing widened by the ratio, so that the nodes between keys stay
// within the budget (plus one interval per segment for the rounding up).
double widened_spacing(const std::vector<AttitudeKey>& keys, double max_spacing) {
  double between = 0.0;  // nodes between keys at max_spacing
  for (std::size_t k = 1; k < keys.size(); ++k) {
    between += static_cast<double>(intervals_for(span(keys[k - 1], keys[k]), max_spacing) - 1);
  }
  const double budget = static_cast<double>(kTrimScheduleNodeBudget);
  return between <= budget ? max_spacing : max_spacing * (between / budget);
}

}  // namespace

TrimSchedule::TrimSchedule(const Vehicle& vehicle, const std::vector<AttitudeKey>& keys,
                           const TrimLimits& limits, double max_spacing) {
  assert(!keys.empty() && max_spacing > 0.0);
  spacing_ = widened_spacing(keys, max_spacing);
  nodes_.push_back(
      {keys.front().t,
       trim_or_throw(vehicle, keys.front().attitude, limits, keys.front().t, 0, true).actuators});
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const AttitudeKey& a = keys[k - 1];
    const AttitudeKey& b = keys[k];
    const long intervals = intervals_for(span(a, b), spacing_);
    for (long j = 1; j <= intervals; ++j) {
      const bool at_key = j == intervals;
      const double u = static_cast<double>(j) / static_cast<double>(intervals);
      const double t = at_key ? b.t : a.t + u * (b.t - a.t);
      const EulerAngles attitude = at_key ? b.attitude : lerp(a.attitude, b.attitude, u);
      const Node node{t, trim_or_throw(vehicle, attitude, limits, t, k, at_key).actuators};

      // The interpolation error at the interval's midpoint, against the exact trim there.
      const Node& previous = nodes_.back();
      const double u_mid = (static_cast<double>(j) - 0.5) / static_cast<double>(intervals);
      const double t_mid = a.t + u_mid * (b.t - a.t);
      const EulerAngles attitude_mid = lerp(a.attitude, b.attitude, u_mid);
      const Trim exact = trim_or_throw(vehicle, attitude_mid, limits, t_mid, k, false);
      const ActuatorValues interpolated = lerp(previous.actuators, node.actuators, 0.5);
      error_.rotor_speed = std::max(
          error_.rotor_speed,
          (interpolated.rotor_speeds - exact.actuators.rotor_speeds).cwiseAbs().maxCoeff());
      error_.tilt =
          std::max(error_.tilt, (interpolated.tilts - exact.actuators.tilts).cwiseAbs().maxCoeff());
      error_.relative_residual =
          std::max(error_.relative_residual,
                   evaluate_trim(vehicle, attitude_mid, interpolated).relative_residual);
      nodes_.push_back(node);
    }
  }
}

ActuatorValues TrimSchedule::at(double t) const {
  // The last node whose t <= `t`; held before the first and after the last.
  const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                                   [](double time, const Node& n) { return time < n.t; });
  if (it == nodes_.begin()) return nodes_.front().actuators;
  if (it == nodes_.end()) return nodes_.back().actuators;
  const Node& a = *std::prev(it);
  const Node& b = *it;
  return lerp(a.actuators, b.actuators, (t - a.t) / (b.t - a.t));
}

namespace {

// Bitwise equality of two values made of doubles only (no padding, no pointer): equal bits mean
// equal values, and -0 / +0, which trigonometry tells apart, count as different.
template <class T>
bool same_bits(const T& a, const T& b) {
  static_assert(std::is_trivially_destructible_v<T> && sizeof(T) % sizeof(double) == 0,
                "doubles only");
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// The cache key compares these structs bitwise: a field that is not a double (or a new double that
// the count below does not know about) must be looked at here before the count is updated.
static_assert(sizeof(Vehicle) == 23 * sizeof(double), "Vehicle: doubles only (trim cache key)");
static_assert(sizeof(AttitudeKey) == 4 * sizeof(double), "AttitudeKey: doubles only");
static_assert(sizeof(TrimLimits) == 4 * sizeof(double), "TrimLimits: doubles only");

struct CacheEntry {
  Vehicle vehicle;
  std::vector<AttitudeKey> keys;
  TrimLimits limits;
  double max_spacing = 0.0;  // [rad]
  std::shared_ptr<const TrimSchedule> schedule;

  bool matches(const Vehicle& v, const std::vector<AttitudeKey>& k, const TrimLimits& l,
               double spacing) const {
    return same_bits(vehicle, v) && same_bits(limits, l) && same_bits(max_spacing, spacing) &&
           keys.size() == k.size() &&
           std::equal(keys.begin(), keys.end(), k.begin(),
                      [](const AttitudeKey& a, const AttitudeKey& b) { return same_bits(a, b); });
  }
};

std::mutex g_cache_mutex;
std::vector<CacheEntry> g_cache;  // most recently used first; at most kTrimScheduleCacheSize

}  // namespace

std::shared_ptr<const TrimSchedule> shared_trim_schedule(const Vehicle& vehicle,
                                                         const std::vector<AttitudeKey>& keys,
                                                         const TrimLimits& limits,
                                                         double max_spacing) {
  {
    const std::lock_guard<std::mutex> lock(g_cache_mutex);
    const auto hit = std::find_if(g_cache.begin(), g_cache.end(), [&](const CacheEntry& e) {
      return e.matches(vehicle, keys, limits, max_spacing);
    });
    if (hit != g_cache.end()) {
      std::rotate(g_cache.begin(), hit, hit + 1);
      return g_cache.front().schedule;
    }
  }
  // Computed outside the lock (it takes milliseconds per node); two threads asking for the same
  // new schedule at once both compute it, with the same result.
  auto schedule = std::make_shared<const TrimSchedule>(vehicle, keys, limits, max_spacing);
  const std::lock_guard<std::mutex> lock(g_cache_mutex);
  if (g_cache.size() == kTrimScheduleCacheSize) g_cache.pop_back();
  g_cache.insert(g_cache.begin(), CacheEntry{vehicle, keys, limits, max_spacing, schedule});
  return schedule;
}

}  // namespace tiltsim
