// tiltsim: command-line batch simulator of the single-axis tilting-rotor quadcopter.
// Builds the command line (each command registers its own subcommand), parses it, runs the chosen
// command and returns its exit code (exit_code.hpp); what a command throws is reported here.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "batch_command.hpp"
#include "diff_command.hpp"
#include "envelope_command.hpp"
#include "exit_code.hpp"
#include "help_text.hpp"
#include "run_arguments.hpp"
#include "run_command.hpp"
#include "schema_command.hpp"
#include "signal_cleanup.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/core/version.hpp"
#include "trim_command.hpp"
#include "validate_command.hpp"

int main(int argc, char** argv) {
  namespace cli = tiltsim::cli;
  cli::ignore_file_size_signal();  // `ulimit -f`: a reported write error, not a silent death
  // Named "tiltsim" whatever argv[0] is, so that every usage line reads "tiltsim COMMAND ...".
  CLI::App app{"tiltsim - batch simulator of the single-axis tilting-rotor quadcopter", "tiltsim"};
  // CLI11's usage errors quote the arguments: escaped (core/printable.hpp) like every message.
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    std::string message = CLI::FailureMessage::simple(failed, e);
    const std::string what = e.what();
    if (message.compare(0, what.size(), what) == 0)
      message.replace(0, what.size(), tiltsim::printable(what));
    return message;
  });
  app.set_version_flag("--version", std::string("tiltsim ") + tiltsim::kVersion);
  app.require_subcommand(1);

  cli::RunArguments run;
  CLI::App* run_cmd = cli::add_run_subcommand(app, run);
  cli::BatchOptions batch;
  CLI::App* batch_cmd = cli::add_batch_subcommand(app, batch);
  cli::ValidateOptions validate;
  CLI::App* validate_cmd = cli::add_validate_subcommand(app, validate);
  cli::DiffOptions diff;
  CLI::App* diff_cmd = cli::add_diff_subcommand(app, diff);
  cli::TrimOptions trim;
  CLI::App* trim_cmd = cli::add_trim_subcommand(app, trim);
  cli::EnvelopeOptions envelope;
  CLI::App* envelope_cmd = cli::add_envelope_subcommand(app, envelope);
  cli::SchemaOptions schema;
  CLI::App* schema_cmd = cli::add_schema_subcommand(app, schema);
  app.footer(cli::help_footer({
      {"",
       {"tiltsim COMMAND --help shows a command's options and examples. The examples' paths are",
        "those of the source tree (see Files)."}},
      {"Exit status",
       {"0  ok",
        "1  the work failed: a run diverged, the CSVs differ (diff), no trim exists (trim)",
        "2  bad input or usage: a located message FILE:LINE:COL: key.path: problem; no output",
        "3  internal error: a bug to report"}},
      {"Files",
       {"scenarios/  the shipped scenarios (installed: share/tiltsim/scenarios/)",
        "configs/    the shipped vehicles and gains (installed: share/tiltsim/configs/)"}},
      cli::examples({"tiltsim run scenarios/paper_pitch18.yaml -o run.csv --summary run.yaml",
                     "tiltsim trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 18"}),
  }));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input; --help and --version exit 0. A command given nothing at all
    // prints its usage and examples instead of CLI11's "X is required".
    if (const CLI::App* bare = cli::command_without_arguments(app, argc, e)) {
      std::fputs(cli::no_arguments_help(app, *bare).c_str(), stderr);
      return cli::exit_status(cli::ExitCode::kBadInput);
    }
    return cli::exit_status(app.exit(e) == 0 ? cli::ExitCode::kOk : cli::ExitCode::kBadInput);
  }
  return cli::exit_status(cli::report_errors([&] {
    if (*run_cmd) return cli::run_command(cli::finish_run_options(run));
    if (*batch_cmd) return cli::batch_command(batch);
    if (*validate_cmd) return cli::validate_command(validate);
    if (*diff_cmd) return cli::diff_command(diff);
    if (*trim_cmd) return cli::trim_command(trim);
    if (*envelope_cmd) return cli::envelope_command(envelope);
    if (*schema_cmd) return cli::schema_command(schema);
    throw std::logic_error("no command was parsed");  // require_subcommand(1) makes one
  }));
}
