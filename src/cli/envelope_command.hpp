// `tiltsim envelope VEHICLE`: over a roll-pitch grid, which attitudes can be held and their trims
// (envelope.hpp), as CSV.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct EnvelopeOptions {
  std::string vehicle_path;
  double step_deg = 1.0;                     // [deg]
  double max_deg = 60.0;                     // [deg]
  std::string output_path = "envelope.csv";  // "-": stdout
  std::string tilts = "paired";              // paired | independent
};

// Registers the subcommand on `app`, filling `options` when parsed.
CLI::App* add_envelope_subcommand(CLI::App& app, EnvelopeOptions& options);

// kOk; kFailure when the CSV could not be written; throws InputError for a bad vehicle file or
// argument and OutputError for an output that cannot be opened.
ExitCode envelope_command(const EnvelopeOptions& options);

}  // namespace tiltsim::cli
