// The trim feedforward of `controller: {hover: trim}`: the exact trim (trim.hpp) along a
// hover-attitude schedule, computed once before the run so that the step loop only looks it up.
//
// The schedule is linear in time between its keys (reference.hpp), so the trim is a smooth
// function of t on each segment. Nodes: every key, plus nodes spaced evenly along each segment so
// that roll and pitch change by at most `max_spacing` between neighbours (widened when the nodes
// between keys would exceed kTrimScheduleNodeBudget). Between nodes the rotor
// speeds and tilts are interpolated linearly in t; before the first key and after the last they
// are held, as the reference is. docs/trim.md, "Trim feedforward", gives the interpolation error.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "tiltsim/control/reference.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/trim/trim.hpp"

namespace tiltsim {

// An attitude on the schedule that cannot be held. Bad input: the loader locates it at the
// attitude entry `key_index` (the key itself, or the end of the segment leading to it).
class TrimScheduleError : public InputError {
 public:
  TrimScheduleError(std::size_t key_index, const std::string& message)
      : InputError(message), key_index_(key_index) {}
  std::size_t key_index() const { return key_index_; }

 private:
  std::size_t key_index_;
};

// Default node spacing: 0.1 deg of roll or pitch (docs/trim.md measures the error it leaves).
constexpr double kTrimScheduleSpacing = 0.1 * kPi / 180.0;  // [rad]

// The cost bound: at most this many nodes between the keys (each costs two trim solves, the node
// and the midpoint check, tens of microseconds each). A schedule that would need more at its
// spacing, one swinging tens of degrees at every entry, gets a spacing widened by the ratio, so a
// schedule costs two solves per key plus at most 2 (budget + keys) solves: linear in its entries.
// The paper's ramp to 18 deg has 180; a 4 MiB schedule swinging 40 deg at each of its 75 000
// entries would have 30 million (docs/reliability.md, "Cost of hostile input").
constexpr std::size_t kTrimScheduleNodeBudget = 20'000;

// Largest difference between the interpolated and the exact trim, over the midpoints of all
// intervals between nodes (where linear interpolation errs most), measured at construction.
struct TrimInterpolationError {
  double rotor_speed = 0.0;  // [rad/s] max |w_interpolated - w_exact|
  double tilt = 0.0;         // [rad]   max |tilt_interpolated - tilt_exact|
  double relative_residual =
      0.0;  // [-] largest relative residual (trim.hpp) of an interpolated trim
};

class TrimSchedule {
 public:
  // Throws TrimScheduleError (with the reason and the nearest attitude that can be held) when a
  // node of the schedule has no trim within `limits`.
  TrimSchedule(const Vehicle& vehicle, const std::vector<AttitudeKey>& keys,
               const TrimLimits& limits = {}, double max_spacing = kTrimScheduleSpacing);

  // The operating point (rotor speeds, tilts) for the reference attitude at time t [s].
  ActuatorValues at(double t) const;

  const TrimInterpolationError& interpolation_error() const { return error_; }
  std::size_t node_count() const { return nodes_.size(); }
  // [rad] the spacing used: max_spacing, or wider when the node budget binds.
  double node_spacing() const { return spacing_; }

 private:
  struct Node {
    double t = 0.0;            // [s]
    ActuatorValues actuators;  // the exact trim at the reference attitude at t
  };
  std::vector<Node> nodes_;  // t non-decreasing; one per key at least
  double spacing_ = 0.0;     // [rad]
  TrimInterpolationError error_;
};

// TrimSchedule(vehicle, keys, limits), computed once per distinct input: the loader, which
// validates a scenario by computing its schedule, and simulate(), which flies it, share one
// computation (each trim costs milliseconds). The cache is keyed on everything the schedule depends
// on — the whole Vehicle, the attitude keys, the limits and the node spacing — compared bitwise, so
// a changed vehicle (or schedule) can never be served a stale entry; it holds the last
// kTrimScheduleCacheSize distinct inputs (least recently used dropped first) and is safe to call
// from several threads. A schedule that cannot be computed throws TrimScheduleError and is not
// cached.
constexpr std::size_t kTrimScheduleCacheSize = 4;

std::shared_ptr<const TrimSchedule> shared_trim_schedule(const Vehicle& vehicle,
                                                         const std::vector<AttitudeKey>& keys,
                                                         const TrimLimits& limits,
                                                         double max_spacing = kTrimScheduleSpacing);

}  // namespace tiltsim
