// Overrides of scenario values from the command line: `--set key.path=value`, applied to the
// scenario's YAML tree (scenario_document.hpp) before the strict loader reads it, so an overridden
// value is validated exactly like one in the file.
//
// key.path: dotted keys with optional sequence indices, e.g. `sim.dt`, `initial.position`,
// `reference.waypoints[1].t`, `vehicle.mass`, `gains.kp_phi`. `vehicle.*` and `gains.*` edit the
// file the scenario names (or its inline map). Missing maps on the way are created (the loader then
// rejects them if they are unknown); an index must exist, or equal the length to append at the end.
// value: one line of YAML flow text: `0.002`, `rk4`, `[0, 0, 1]`, `{t: 2, position: [0, 0, 1]}`;
// a control character (a newline, which could start a second document) or invalid UTF-8 is
// refused. Order: overrides apply in order, a later value for the same key wins, and a whole
// subtree after a key inside it (`vehicle.mass=0.5` then `vehicle=FILE`) is refused (docs/cli.md).
#pragma once

#include <string>
#include <vector>

namespace tiltsim {

struct Override {
  std::string argument;  // as the user wrote it, for messages: "--set sim.dt=0.002", "--dt 0.002"
  std::string key_path;  // e.g. "reference.waypoints[1].t"
  std::string value;     // YAML text
};

// "KEY=VALUE" (split at the first '=') into an Override whose argument reads "--set KEY=VALUE".
// Throws InputError "--set TEXT: expected KEY=VALUE ..." when there is no key.
Override parse_set_argument(const std::string& text);

}  // namespace tiltsim
