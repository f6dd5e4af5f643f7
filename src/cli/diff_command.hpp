// `tiltsim diff A.csv B.csv`: compares two CSV time series row by row, matched by t (csv_diff.hpp),
// and prints a check-case style report on stdout.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct DiffOptions {
  std::string path_a;
  std::string path_b;
  double rtol = 0.0;
  double atol = 0.0;
  std::vector<std::string> columns;  // empty: all
};

// Registers the subcommand on `app`, filling `options` when parsed.
CLI::App* add_diff_subcommand(CLI::App& app, DiffOptions& options);

// kOk within tolerance; kFailure outside it (or NaN/inf, different columns or t's); throws
// InputError for an unreadable file or a negative tolerance.
ExitCode diff_command(const DiffOptions& options);

}  // namespace tiltsim::cli
