// `tiltsim trim VEHICLE --roll-deg R --pitch-deg P`: the exact tilted hover at one attitude
// (trim.hpp), reported as YAML, JSON or text on stdout.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct TrimOptions {
  std::string vehicle_path;
  double roll_deg = 0.0;   // [deg]
  double pitch_deg = 0.0;  // [deg]
  double yaw_deg = 0.0;    // [deg]
  std::string format = "yaml";
  std::string tilts = "paired";  // paired | independent (trim/independent_trim.hpp)
};

// Registers the subcommand on `app`, filling `options` when parsed.
CLI::App* add_trim_subcommand(CLI::App& app, TrimOptions& options);

// kOk with a trim; kFailure when the attitude cannot be held (the report says why); throws
// InputError for a bad vehicle file or argument.
ExitCode trim_command(const TrimOptions& options);

}  // namespace tiltsim::cli
