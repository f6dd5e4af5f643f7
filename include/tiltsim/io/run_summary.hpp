// The machine-readable record of one run (`tiltsim run --summary FILE`): the scenario's settings,
// whether it diverged, and the metrics of metrics.hpp, as YAML, JSON or one CSV row (header and one
// line). The fields and their order are fixed, whatever the run, so rows of many runs line up;
// a figure that does not apply (tracking in open loop, settling never reached) is null (CSV:
// empty).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tiltsim/sim/scenario.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim {

enum class SummaryFormat { kYaml, kJson, kCsv };

// From the file name's extension: .yaml/.yml, .json, .csv (case-sensitive); empty otherwise.
std::optional<SummaryFormat> summary_format_for_path(const std::string& path);

struct SummaryField {
  enum class Kind { kNumber, kString, kBool, kNull };
  std::string name;  // with its unit: "rms_position_error_m"
  Kind kind = Kind::kNull;
  std::string text;  // numbers in shortest round-trip form; strings raw; bools "true"/"false"
};

// `wall_time` [s]: the caller's measure of the run (the library keeps no clock).
std::vector<SummaryField> run_summary_fields(const Scenario& scenario, const RunResult& result,
                                             double wall_time);

// The field names in order (the CSV header), identical for every run.
std::vector<std::string> run_summary_columns();

std::string format_run_summary(const std::vector<SummaryField>& fields, SummaryFormat format);

// `s` as a double-quoted string, valid in both JSON and YAML (control characters escaped).
std::string json_string(const std::string& s);

}  // namespace tiltsim
