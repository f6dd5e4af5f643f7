// A scenario file as a YAML tree before validation, with the vehicle and gains sections it
// includes (a path to a file, or a map inline). Overrides (overrides.hpp) edit this tree, then
// read_scenario (loader.hpp) validates it with the same strict loader as a file without overrides.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/applied_overrides.hpp"
#include "config/yaml_reader.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

struct ScenarioDocument {
  YamlValue root;                          // the scenario file's tree
  std::optional<YamlValue> vehicle;        // resolved `vehicle` section, once an override needed it
  std::optional<YamlValue> gains;          // resolved `gains` section, likewise
  std::vector<AppliedOverride> overrides;  // what was applied, in order (for error attribution)
};

// The scenario file's tree, nothing resolved or validated yet (throws InputError if unreadable or
// malformed YAML).
ScenarioDocument load_scenario_document(const std::string& path);

// The file's tree with `overrides` applied (applied_overrides.hpp), and its validation by the
// strict loader: the two halves of load_scenario (loader.cpp). `input_files` (when not null)
// receives the files read: the scenario's, then its vehicle and gains files.
ScenarioDocument load_scenario_document(const std::string& path,
                                        const std::vector<Override>& overrides);
Scenario read_scenario(const ScenarioDocument& doc,
                       std::vector<std::string>* input_files = nullptr);

// Names of the sections that may be a file path: "vehicle", "gains".
bool is_includable_section(const std::string& key);

// The section `value` (a child of a file `including_file`): the map itself when inline, else the
// file it names (relative to `including_file`) loaded with key prefix `value.path`. An unreadable
// file is reported at `value`'s position.
YamlValue load_section(const YamlValue& value, const std::string& including_file);

// The `key` section ("vehicle" | "gains") of the document: the cached resolved one if an override
// resolved it, else load_section() of the root's entry. Empty if the root has no such key.
std::optional<YamlValue> document_section(const ScenarioDocument& doc, const std::string& key);

// The effective configuration: the root tree with the vehicle and gains sections inlined, as YAML
// text that loads into the same Scenario (same CSV bytes). `header_comment` lines are prefixed "#
// ".
std::string effective_config_yaml(const ScenarioDocument& doc,
                                  const std::vector<std::string>& header_comment);

}  // namespace tiltsim
