// Strict reading of the `feedback:` and `faults:` keys of a scenario (their entries are in
// key_tables.hpp; located errors "FILE:LINE:COL: key.path: what is wrong"). docs/faults.md.
#pragma once

#include <vector>

#include "config/yaml_reader.hpp"
#include "tiltsim/sim/faults.hpp"
#include "tiltsim/sim/feedback.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

// feedback: rate_hz a whole number of steps of sim.dt (at most one per step), delay_s a whole
// number of steps shorter than sim.duration, every sigma >= 0.
FeedbackSettings read_feedback(const YamlValue& value, const SimSettings& sim);

// faults: each entry exactly one of rotor (with effectiveness) and servo (with stuck: true).
std::vector<Fault> read_faults(const std::vector<YamlValue>& items);  // the faults: list

}  // namespace tiltsim
