// Divergence: when a run stops early. The limits of sim.abort, the record of why a run stopped
// (RunFailure), and the per-step health checks of the simulation loop: the first non-finite state
// component, or the first limit of sim.abort the state breaks; the values written with a row (the
// command and the applied actuators: finite, tilts inside the model's domain); the speed of a
// ground contact. Cheap: a few dozen comparisons per step, no trigonometry.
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
// max_speed 100 m/s and max_distance 10 km from the origin of W are far beyond anything a small
// multirotor flies (the shipped scenarios stay below 3 m/s and 10 m) and catch a runaway state
// long before it overflows (a finite but absurd z = 5e294 m). max_impact_speed 3 m/s is a hard
// landing for a small multirotor (a drop from about 0.46 m); a faster contact is a crash.
// A limit no state can reach switches it off (e.g. max_tilt_deg: 180, max_speed: 1e300).
// Default-constructed, every limit is off (only a non-finite state stops the run): a Scenario built
// in code gets no limit it did not ask for. A scenario file starts from scenario_abort_defaults().
struct AbortLimits {
  double max_tilt_deg =
      180.0;  // [deg] body tilt from vertical: angle between z_B and z_W, (0, 180]
  double max_rate =
      std::numeric_limits<double>::infinity();  // [rad/s] largest allowed |p|, |q|, |r|
  double min_altitude =
      -std::numeric_limits<double>::infinity();                // [m] smallest allowed z (W, z up)
  double max_speed = std::numeric_limits<double>::infinity();  // [m/s] largest allowed |v_WB| (W)
  double max_distance =
      std::numeric_limits<double>::infinity();  // [m] largest allowed |p_WB|, from the origin of W
  double max_impact_speed =
      std::numeric_limits<double>::infinity();  // [m/s] largest allowed -vz at ground contact
};

// The limits of a scenario file without `sim.abort` (each key of sim.abort replaces its own):
// a body tilt past 80 deg, a body rate past 50 rad/s, a fall 0.1 m below the ground plane, a speed
// past 100 m/s, 10 km from the origin or a ground contact faster than 3 m/s means the vehicle is
// lost for any mission this tool flies.
inline AbortLimits scenario_abort_defaults() {
  AbortLimits limits{80.0, 50.0, -0.1};
  limits.max_speed = 100.0;        // [m/s]
  limits.max_distance = 10'000.0;  // [m]
  limits.max_impact_speed = 3.0;   // [m/s]
  return limits;
}

// Not a sim.abort key: the limit_key of a RunFailure whose actuator tilt left the model's domain
// (-90, 90) deg (kTiltDomainDeg, model/allocation.hpp), where the thrust turns past horizontal.
inline constexpr const char* kTiltDomainLimit = "tilt_domain";

// Why a run stopped early: a non-finite state, or a limit of sim.abort (divergence.hpp).
struct RunFailure {
  double t = 0.0;         // [s] time of the offending state
  std::string variable;   // e.g. "vz", "body_tilt_deg", "tilt2_deg", "cmd_tilt1_deg", "speed"
  double value = 0.0;     // the offending value, in the variable's unit
  std::string limit_key;  // e.g. "sim.abort.max_rate", kTiltDomainLimit; empty: not finite
  double limit = 0.0;     // the limit, in the key's unit
};

// The one test of a state against the limits: nullopt when `state` (at time `t`) is finite and
// within `limits`, else the first offence. Variables are named as in the CSV (x..r), plus qx..qw
// for the quaternion, body_tilt_deg for the tilt from vertical, speed for |v_WB| and distance for
// |p_WB|; an actuator tilt outside (-90, 90) deg breaks kTiltDomainLimit. Pure; the loader uses it
// to reject an initial state outside sim.abort.
std::optional<RunFailure> divergence(const State& state, double t, const AbortLimits& limits);

// The same test for every step of a run, with cos(max_tilt_deg) computed once (a step costs no
// trigonometry): check(state, t) == divergence(state, t, limits), always.
class AbortCheck {
 public:
  explicit AbortCheck(const AbortLimits& limits);

  std::optional<RunFailure> check(const State& state, double t) const;

  // The values a row at time `t` writes besides the state: the command (cmd_* columns) and the
  // applied actuators. Every one must be finite and every tilt inside (-90, 90) deg. The loop
  // tests them before writing the row, so a written row never holds one that is not.
  std::optional<RunFailure> check_row(const ActuatorValues& command, const ActuatorValues& applied,
                                      double t) const;

  // A ground contact at time `t` whose vertical speed before the contact, -vz [m/s], exceeds
  // max_impact_speed.
  std::optional<RunFailure> check_impact(double impact_speed, double t) const;

 private:
  AbortLimits limits_;
  double cos_max_tilt_;     // [1] cos(max_tilt_deg), so a step costs no trigonometry
  double max_speed_sq_;     // [m^2/s^2] max_speed^2, so a step costs no square root
  double max_distance_sq_;  // [m^2] max_distance^2
};

// One line for the user: "tilt_deg = 81.2 exceeds sim.abort.max_tilt_deg = 80",
// "vz became non-finite (nan)" or "tilt1_deg = 33641 is outside the model's tilt domain ...".
std::string describe(const RunFailure& failure);

}  // namespace tiltsim
