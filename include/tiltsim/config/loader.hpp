// Strict YAML loading of scenario, vehicle and gains files into validated structs.
// Every struct lists its keys: an unknown key, a missing key, a wrong type or length, a non-finite
// number or a non-physical value throws InputError whose message is
// "FILE:LINE:COL: key.path: what is wrong" (line and column 1-based).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tiltsim/config/overrides.hpp"
#include "tiltsim/control/gains.hpp"
#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

// `path` with `overrides` applied (overrides.hpp), then validated. Errors from an overridden value
// name its argument instead of a file position: "--set sim.dt=-1: sim.dt: must be > 0 (got -1)".
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

// The effective configuration of `path` with `overrides`: the scenario with its vehicle and gains
// sections inlined, as YAML text that loads into the same Scenario (same CSV bytes), each line of
// `header_comment` first as a "# " comment. Throws InputError like load_scenario.
std::string effective_config_yaml(const std::string& path, const std::vector<Override>& overrides,
                                  const std::vector<std::string>& header_comment);

Vehicle load_vehicle(const std::string& path);
Gains load_gains(const std::string& path);

// The same loaders on text in memory, read as if it were the file `virtual_path`: messages name
// it, and files the text refers to (vehicle, gains) resolve relative to it and are read from disk.
// Same checks, same messages (used by the fuzz harness, fuzz/fuzz_config.cpp).
Scenario load_scenario_text(std::string_view text, const std::string& virtual_path);
Vehicle load_vehicle_text(std::string_view text, const std::string& virtual_path);
Gains load_gains_text(std::string_view text, const std::string& virtual_path);

// kGains: the paper law's gains; kGainsFullPose: those of controller.law full_pose.
enum class ConfigKind { kScenario, kVehicle, kGains, kGainsFullPose };

inline constexpr EnumNames<ConfigKind, 4> kConfigKindNames = {{
    {ConfigKind::kScenario, "scenario"},
    {ConfigKind::kVehicle, "vehicle"},
    {ConfigKind::kGains, "gains"},
    {ConfigKind::kGainsFullPose, "gains_full_pose"},
}};
static_assert(lists_each_enumerator_in_order(kConfigKindNames));

constexpr std::string_view config_kind_name(ConfigKind kind) {
  return enum_name(kConfigKindNames, kind);
}

// Tells a scenario (has `sim`), a vehicle (has `mass`), a gains file (has `kp_phi`) and a
// full-pose gains file (has `kp_attitude`) apart.
ConfigKind detect_config_kind(const std::string& path);

// Loads and validates `path` as whatever kind it is; returns the kind.
ConfigKind validate_config_file(const std::string& path);
ConfigKind validate_config_text(std::string_view text, const std::string& virtual_path);

}  // namespace tiltsim
