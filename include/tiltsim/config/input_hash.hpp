// The identity of a run's resolved inputs: one hash of everything that decides what the run
// computes, so that a stored result can be checked against the inputs it would have now
// (scripts/sweep_gains.sh reruns a run whose summary's `input_hash` differs).
#pragma once

#include <string>
#include <vector>

#include "tiltsim/config/overrides.hpp"

namespace tiltsim {

// FNV-1a 64 (core/fnv1a.hpp) of the effective configuration of `path` with `overrides`, as
// effective_config_yaml (loader.hpp) writes it without a header: the scenario with its vehicle and
// gains inlined and every override applied (--set, --dt, --integrator), so an edit of the scenario,
// vehicle or gains file or another override changes it, while comments, the files' names and
// where they lie do not. 16 lowercase hex digits. Not cryptographic (detects change, not forgery).
// Throws InputError like load_scenario.
std::string input_hash(const std::string& path, const std::vector<Override>& overrides);

}  // namespace tiltsim
