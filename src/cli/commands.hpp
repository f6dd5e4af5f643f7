// The tiltsim subcommands. Each returns the process exit code: 0 ok, 1 the run failed (or, for
// diff, the files differ), 2 bad input or usage. Errors are reported on stderr; nothing else in the
// program exits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tiltsim/config/overrides.hpp"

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

struct DiffOptions {
  std::string path_a;
  std::string path_b;
  double rtol = 0.0;
  double atol = 0.0;
  std::vector<std::string> columns;  // empty: all
};

int run_command(const RunOptions& options);
int validate_command(const std::vector<std::string>& paths);
int diff_command(const DiffOptions& options);

}  // namespace tiltsim::cli
