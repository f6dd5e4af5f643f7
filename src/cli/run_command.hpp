// `tiltsim run SCENARIO`: simulates a scenario and writes its CSV time series, and on request its
// summary record (--summary) and its effective configuration (--dump-config).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "exit_code.hpp"
#include "tiltsim/config/overrides.hpp"
#include "tiltsim/io/run_summary.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim::cli {

struct RunOptions {
  std::string scenario_path;
  std::string output_path;  // empty: <scenario name>.csv in the current directory; "-": stdout
  std::vector<Override> overrides;  // --set, then --dt and --integrator (sugar for sim.*)
  std::string summary_path;         // --summary: empty for none; format from the extension
  std::string dump_config_path;     // --dump-config: empty for none
  bool quiet = false;               // -q: no summary line, no progress line
  bool progress = true;             // false: never a progress line (batch jobs share stderr)
};

// What `run` checks before it writes anything: the summary's format (from its extension) and the
// scenario loaded with its overrides; the CSV's path.
struct CheckedRun {
  Scenario scenario;
  std::string output;  // -o, else <scenario name>.csv (as the run names it)
  std::optional<SummaryFormat> summary_format;  // empty: no --summary
};

// Throws InputError where the run would, before it runs: `tiltsim batch` checks every job with it
// before any job starts.
CheckedRun check_run(const RunOptions& options);

struct RunArguments;  // run_arguments.hpp

// Registers the subcommand on `app`, filling `args` when parsed (finish_run_options makes the
// RunOptions).
CLI::App* add_run_subcommand(CLI::App& app, RunArguments& args);

// kOk; kFailure when the run diverged or its output could not be written while running; kBadInput
// for bad input or an output that cannot be opened. Reports its errors itself (report_errors), so
// that each job of `tiltsim batch` gets the exit code and message a `tiltsim run` would.
ExitCode run_command(const RunOptions& options);

}  // namespace tiltsim::cli
