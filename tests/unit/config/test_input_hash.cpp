// The hash of a run's resolved inputs (config/input_hash.hpp): the same for the same effective
// configuration, another after any override that changes a value.
#include <catch2/catch.hpp>

#include "tiltsim/config/input_hash.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/fnv1a.hpp"

namespace {
const std::string kHover = std::string(TILTSIM_SOURCE_DIR) + "/scenarios/hover.yaml";
}

TEST_CASE("input_hash is FNV-1a 64 of the effective configuration without its header") {
  const std::string hash = tiltsim::input_hash(kHover, {});
  CHECK(hash.size() == 16);
  CHECK(hash == tiltsim::hex64(tiltsim::fnv1a64(tiltsim::effective_config_yaml(kHover, {}, {}))));
  CHECK(hash == tiltsim::input_hash(kHover, {}));
}

TEST_CASE("input_hash changes with an override, also a --dt one") {
  const std::string plain = tiltsim::input_hash(kHover, {});
  CHECK(tiltsim::input_hash(kHover, {{"--set gains.kp_x=5", "gains.kp_x", "5"}}) != plain);
  CHECK(tiltsim::input_hash(kHover, {{"--dt 0.002", "sim.dt", "0.002"}}) != plain);
  CHECK(tiltsim::input_hash(kHover, {{"--set sim.duration=7", "sim.duration", "7"}}) != plain);
}
