// The options of `tiltsim run`, registered on a CLI11 app: shared by the `run` subcommand and by
// each line of a `tiltsim batch` jobs file, so both accept exactly the same arguments.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace tiltsim::cli {

struct RunArguments {
  RunOptions options;             // everything but the overrides, filled by CLI11
  std::vector<std::string> sets;  // --set KEY=VALUE, as given
  std::string dt;                 // --dt S
  std::string integrator;         // --integrator NAME
  std::string seed;               // --seed N
  CLI::Option* dt_option = nullptr;
  CLI::Option* integrator_option = nullptr;
  CLI::Option* seed_option = nullptr;
};

// Adds the positional scenario and the options of `run` to `app`, bound to `args`.
void add_run_options(CLI::App& app, RunArguments& args);

// The RunOptions with the overrides: the --set values, then --dt, --integrator and --seed. Throws
// InputError for a malformed --set.
RunOptions finish_run_options(const RunArguments& args);

}  // namespace tiltsim::cli
