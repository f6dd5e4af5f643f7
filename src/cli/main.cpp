// tiltsim: command-line batch simulator of the single-axis tilting-rotor quadcopter.
// Parses arguments, dispatches to a subcommand, and returns its exit code.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "batch_command.hpp"
#include "commands.hpp"
#include "run_arguments.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/version.hpp"
#include "trim_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tiltsim: batch simulator of the single-axis tilting-rotor quadcopter"};
  app.set_version_flag("--version", std::string("tiltsim ") + tiltsim::kVersion);
  app.require_subcommand(1);

  tiltsim::cli::RunArguments run;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate a scenario and write its CSV time series");
  tiltsim::cli::add_run_options(*run_cmd, run);

  tiltsim::cli::BatchOptions batch;
  CLI::App* batch_cmd = tiltsim::cli::add_batch_subcommand(app, batch);

  std::vector<std::string> files;
  CLI::App* validate_cmd =
      app.add_subcommand("validate", "Check scenario, vehicle and gains files (exit 0 or 2)");
  validate_cmd->add_option("files", files, "YAML files")->required();

  tiltsim::cli::DiffOptions diff;
  CLI::App* diff_cmd = app.add_subcommand(
      "diff",
      "Compare two CSV time series row by row (matched by t): exit 0 within tolerance, 1 outside it "
      "(or NaN/inf, different columns or t's), 2 unreadable input");
  diff_cmd->add_option("a", diff.path_a, "First CSV (A)")->required();
  diff_cmd->add_option("b", diff.path_b, "Second CSV (B)")->required();
  diff_cmd->add_option("--rtol", diff.rtol, "Relative tolerance (default 0)");
  diff_cmd->add_option("--atol", diff.atol, "Absolute tolerance (default 0)");
  diff_cmd->add_option("--columns", diff.columns, "Compare only these columns (comma-separated)")
      ->delimiter(',');
  tiltsim::cli::TrimOptions trim;
  CLI::App* trim_cmd = tiltsim::cli::add_trim_subcommand(app, trim);
  tiltsim::cli::EnvelopeOptions envelope;
  CLI::App* envelope_cmd = tiltsim::cli::add_envelope_subcommand(app, envelope);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) {
      tiltsim::cli::RunOptions options;
      try {
        options = tiltsim::cli::finish_run_options(run);
      } catch (const tiltsim::InputError& e) {
        std::fprintf(stderr, "tiltsim: error: %s\n", e.what());
        return 2;
      }
      return tiltsim::cli::run_command(options);
    }
    if (*batch_cmd) return tiltsim::cli::batch_command(batch);
    if (*diff_cmd) return tiltsim::cli::diff_command(diff);
    if (*trim_cmd) return tiltsim::cli::trim_command(trim);
    if (*envelope_cmd) return tiltsim::cli::envelope_command(envelope);
    return tiltsim::cli::validate_command(files);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tiltsim: internal error: %s\n", e.what());
    return 3;
  }
}
