// The JSON Schema (draft 2020-12) of a scenario, vehicle or gains file, generated from the key
// tables the strict loader reads every key through (src/config/key_tables.hpp), so the schema and
// the loader cannot drift: types, units (in the descriptions), ranges, vector lengths, enum names,
// required keys, no unknown keys, and a scenario's closed-loop or open-loop form. What relates
// several values (sim.dt within sim.duration, increasing times, the initial state inside
// sim.abort) only the loader checks; the descriptions say so. Printed by `tiltsim schema KIND`,
// shipped as schemas/KIND.schema.json for editors (docs/formats.md).
#pragma once

#include <string>

#include "tiltsim/config/loader.hpp"

namespace tiltsim {

// The schema as JSON text, two-space indented, ending in a newline.
std::string config_schema_json(ConfigKind kind);

}  // namespace tiltsim
