// `tiltsim validate FILE...`: loads and checks each scenario, vehicle or gains file as a run
// would.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct ValidateOptions {
  std::vector<std::string> paths;
};

// Registers the subcommand on `app`, filling `options` when parsed.
CLI::App* add_validate_subcommand(CLI::App& app, ValidateOptions& options);

// "FILE: ok (KIND)" on stderr for each good file, the located error for each bad one; kOk when
// every file is good, else kBadInput (each file is checked, whatever the ones before it held).
ExitCode validate_command(const ValidateOptions& options);

}  // namespace tiltsim::cli
