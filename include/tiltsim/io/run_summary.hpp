// The machine-readable record of one run (`tiltsim run --summary FILE`): the scenario's settings,
// whether it diverged, and the metrics of metrics.hpp, as YAML, JSON or one CSV row (header and one
// line). The fields and their order are fixed, whatever the run, so rows of many runs line up;
// a figure that does not apply (tracking in open loop, settling never reached) is null (CSV:
// empty).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/io/document_writer.hpp"
#include "tiltsim/sim/scenario.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim {

enum class SummaryFormat { kYaml, kJson, kCsv };

// The file name extensions of each format, in the order messages list them.
inline constexpr EnumNames<SummaryFormat, 4> kSummaryFormatExtensions = {{
    {SummaryFormat::kYaml, ".yaml"},
    {SummaryFormat::kYaml, ".yml"},
    {SummaryFormat::kJson, ".json"},
    {SummaryFormat::kCsv, ".csv"},
}};

// From the file name's extension: .yaml/.yml, .json, .csv (case-sensitive); empty otherwise.
std::optional<SummaryFormat> summary_format_for_path(const std::string& path);

// The record: one field per figure, each key with its unit ("rms_position_error_m"), each value a
// number, string, boolean or null (no nesting), so that it is also one CSV row.
// `wall_time` [s]: the caller's measure of the run (the library keeps no clock). `input_hash`: the
// hash of the run's resolved inputs (config/input_hash.hpp), computed by the caller (io/ does not
// read configuration files); empty gives null.
Document run_summary_fields(const Scenario& scenario, const RunResult& result, double wall_time,
                            const std::string& input_hash = {});

// The field names in order (the CSV header), identical for every run.
std::vector<std::string> run_summary_columns();

// YAML and JSON by document_writer.hpp; CSV as a header line and one row (null an empty cell).
std::string format_run_summary(const Document& fields, SummaryFormat format);

}  // namespace tiltsim
