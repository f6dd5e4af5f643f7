// Divergence: when a run stops early. The limits of sim.abort, the record of why a run stopped
// (RunFailure), and the per-step health check of the simulation loop: the first non-finite state
// component, or the first limit of sim.abort the state breaks. Cheap: a dozen comparisons.
// A run whose state leaves the limits is of no use to anyone downstream: it stops with exit 1,
// keeping the rows written so far.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "tiltsim/core/state.hpp"

namespace tiltsim {

// Defaults: the paper's manoeuvres stay within 25 deg of tilt and a few rad/s; 80 deg is close to
// losing all lift, 50 rad/s (about 8 rev/s) is a tumble, and 0.1 m below the start plane of a
// take-off from z = 0 means the vehicle has gone through the ground: with sim.ground on (the
// default, model/ground.hpp) z never goes below 0, so min_altitude acts when the ground is off.
// A limit no state can reach switches it off (e.g. max_tilt_deg: 180).
// Default-constructed, every limit is off (only a non-finite state stops the run): a Scenario built
// in code gets no limit it did not ask for. A scenario file starts from scenario_abort_defaults().
struct AbortLimits {
  double max_tilt_deg =
      180.0;  // [deg] body tilt from vertical: angle between z_B and z_W, (0, 180]
  double max_rate =
      std::numeric_limits<double>::infinity();  // [rad/s] largest allowed |p|, |q|, |r|
  double min_altitude =
      -std::numeric_limits<double>::infinity();  // [m] smallest allowed z (W, z up)
};

// The limits of a scenario file without `sim.abort` (each key of sim.abort replaces its own):
// a body tilt past 80 deg, a body rate past 50 rad/s, or a fall 0.1 m below the ground plane means
// the vehicle is lost for any mission this tool flies.
inline AbortLimits scenario_abort_defaults() { return AbortLimits{80.0, 50.0, -0.1}; }

// Why a run stopped early: a non-finite state, or a limit of sim.abort (divergence.hpp).
struct RunFailure {
  double t = 0.0;         // [s] time of the offending state
  std::string variable;   // e.g. "vz", "body_tilt_deg"
  double value = 0.0;     // the offending value, in the variable's unit
  std::string limit_key;  // e.g. "sim.abort.max_rate"; empty: the value is not finite
  double limit = 0.0;     // the limit, in the key's unit
};

// The one test of a state against the limits: nullopt when `state` (at time `t`) is finite and
// within `limits`, else the first offence. Variables are named as in the CSV (x..r), plus qx..qw
// for the quaternion and body_tilt_deg for the tilt from vertical. Pure; the loader uses it to
// reject an initial state outside sim.abort.
std::optional<RunFailure> divergence(const State& state, double t, const AbortLimits& limits);

// The same test for every step of a run, with cos(max_tilt_deg) computed once (a step costs no
// trigonometry): check(state, t) == divergence(state, t, limits), always.
class AbortCheck {
 public:
  explicit AbortCheck(const AbortLimits& limits);

  std::optional<RunFailure> check(const State& state, double t) const;

 private:
  AbortLimits limits_;
  double cos_max_tilt_;  // [1] cos(max_tilt_deg), so a step costs no trigonometry
};

// One line for the user: "tilt_deg = 81.2 exceeds sim.abort.max_tilt_deg = 80" or
// "vz became non-finite (nan)".
std::string describe(const RunFailure& failure);

}  // namespace tiltsim
