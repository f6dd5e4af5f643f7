// Overrides as applied to a scenario's YAML tree (scenario_document.hpp): where each one was set,
// so that an error the loader raises there is blamed on the override, not on the file.
#pragma once

#include <string>
#include <vector>

#include "config/yaml_reader.hpp"
#include "tiltsim/config/overrides.hpp"

namespace tiltsim {

struct ScenarioDocument;

// An override as applied: errors the loader reports at `blame_path` (or below it, when
// `blame_descendants`) come from this override's value, not from the file.
struct AppliedOverride {
  Override override;
  std::string blame_path;         // the key path the value was set at, or its topmost created map
  bool blame_descendants = true;  // false when the value names a file (vehicle: other.yaml)
};

// Applies `overrides` in order to `doc` and records them in doc.overrides (a whole subtree after
// a key inside it, or a value with a control character, is refused first). Throws InputError
// "ARGUMENT: key.path: problem" for a malformed key path or value, a path through a scalar, or an
// index out of range.
void apply_overrides(ScenarioDocument& doc, const std::vector<Override>& overrides);

// `error`, raised while reading a document with `applied` overrides, re-located at the override
// that caused it ("--set gains.kp_phii=3: gains.kp_phii: unknown key (...)"). An error elsewhere
// keeps its file position and names the overrides of the same section, which may have caused it
// through a cross-check ("sim.duration: must be a whole number of steps of sim.dt (with --dt
// 0.7)").
KeyPathError attribute_error(const KeyPathError& error,
                             const std::vector<AppliedOverride>& applied);

}  // namespace tiltsim
