#include "run_command.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "help_text.hpp"
#include "progress.hpp"
#include "run_arguments.hpp"
#include "signal_cleanup.hpp"
#include "tiltsim/config/input_hash.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/core/version.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/file_identity.hpp"
#include "tiltsim/io/output_estimate.hpp"
#include "tiltsim/io/output_file.hpp"
#include "tiltsim/io/run_summary.hpp"
#include "tiltsim/io/timeseries.hpp"
#include "tiltsim/model/actuators.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/simulation.hpp"
#include "tiltsim/sim/step_warnings.hpp"

namespace tiltsim::cli {
namespace {

// Writes `text` into `file` and commits it, its temporary removed on a signal; throws OutputError.
void write_text(OutputFile& file, const std::string& text, SignalCleanup& cleanup) {
  cleanup.arm(file.temp_path());
  if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size()) {
    throw OutputError(fmt::format("{}: write failed: {}", file.path(), std::strerror(errno)));
  }
  file.commit();
  cleanup.release(file.temp_path());
}

// Writes `text` to `path` atomically (OutputFile); throws OutputError.
void write_file(const std::string& path, const std::string& text, SignalCleanup& cleanup) {
  OutputFile file(path);
  write_text(file, text, cleanup);
}

// Every file the run writes, checked against each other and against every file it read
// (file_identity.hpp) before anything is written: exit 2 for a clash.
void check_run_outputs(const RunOptions& options, const std::string& out,
                       const std::vector<std::string>& input_files) {
  std::vector<NamedPath> outputs = {{options.output_path.empty() ? "the output" : "-o", out}};
  if (!options.summary_path.empty()) outputs.push_back({"--summary", options.summary_path});
  if (!options.dump_config_path.empty()) {
    outputs.push_back({"--dump-config", options.dump_config_path});
  }
  std::vector<NamedPath> inputs;
  for (std::size_t i = 0; i < input_files.size(); ++i) {
    inputs.push_back({i == 0 ? "the scenario" : "the input file", input_files[i]});
  }
  check_outputs(outputs, inputs);
}

std::vector<std::string> dump_header(const RunOptions& options) {
  std::vector<std::string> lines = {
      fmt::format("Effective configuration of {} (tiltsim {}), vehicle and gains inlined.",
                  options.scenario_path, kVersion)};
  for (const Override& o : options.overrides) lines.push_back("  " + o.argument);
  lines.push_back(fmt::format("Replay: tiltsim run {}", options.dump_config_path));
  return lines;
}

void print_summary(const Scenario& scenario, const RunResult& result, const std::string& out) {
  const bool closed_loop = std::holds_alternative<ClosedLoop>(scenario.control);
  std::string line = fmt::format("tiltsim: {} -> {}: {} steps to t = {} s", scenario.name,
                                 out == "-" ? "stdout" : out, result.steps_completed, result.t_end);
  if (closed_loop) {
    const RunMetrics& m = result.metrics;
    const EulerAngles& e = m.max_attitude_error;
    line += fmt::format(
        "; final position error {:.4g} m (RMS {:.4g} m); largest attitude error roll {:.3g} deg, "
        "pitch {:.3g} deg, yaw {:.3g} deg",
        m.final_position_error, m.rms_position_error, rad_to_deg(e.roll), rad_to_deg(e.pitch),
        rad_to_deg(e.yaw));
  }
  if (actuator_model_active(scenario.vehicle.actuators)) {
    line += fmt::format("; time at limits: rotor speed {:.4g} s, tilt {:.4g} s, tilt rate {:.4g} s",
                        result.metrics.time_at_rotor_limit, result.metrics.time_at_tilt_limit,
                        result.metrics.time_at_tilt_rate_limit);
  }
  if (result.failure) line += "; DIVERGED (stopped early)";
  std::fprintf(stderr, "%s\n", printable(line).c_str());  // the name is the file's: escaped
}

// Warns before a run whose CSV would exceed about 1 GB (output_estimate.hpp).
void warn_if_large(const Scenario& scenario, const std::string& out) {
  const RunSize size = estimate_run_size(scenario);
  if (size.bytes <= kLargeOutputBytes) return;
  std::fprintf(stderr,
               "tiltsim: warning: %s will be about %.3g GB (%ld rows of %ld steps); raise "
               "output.every to write fewer rows\n",
               out == "-" ? "stdout" : printable(out).c_str(), size.bytes / 1e9, size.rows,
               size.steps);
}

}  // namespace

CheckedRun check_run(const RunOptions& options) {
  CheckedRun checked;
  if (!options.summary_path.empty()) {
    checked.summary_format = summary_format_for_path(options.summary_path);
    if (!checked.summary_format) {
      throw InputError(fmt::format("--summary {}: unknown format (name it {})",
                                   options.summary_path,
                                   enum_name_list(kSummaryFormatExtensions, ", ", " or ")));
    }
  }
  LoadedScenario loaded = load_scenario_and_inputs(options.scenario_path, options.overrides);
  checked.scenario = std::move(loaded.scenario);
  checked.output =
      options.output_path.empty() ? checked.scenario.name + ".csv" : options.output_path;
  check_run_outputs(options, checked.output, loaded.input_files);
  return checked;
}

namespace {

// The run; throws InputError for bad input and OutputError for an output that cannot be opened
// (report_errors makes both kBadInput).
ExitCode run(const RunOptions& options) {
  const CheckedRun checked = check_run(options);
  const Scenario& scenario = checked.scenario;
  const std::optional<SummaryFormat>& summary_format = checked.summary_format;
  // The hash of the inputs just loaded, for the summary (read again: the loader keeps no text).
  const std::string hash =
      summary_format ? input_hash(options.scenario_path, options.overrides) : std::string();
  for (const std::string& warning : actuator_step_warnings(
           scenario.vehicle.actuators, scenario.sim.dt, scenario.sim.integrator)) {
    std::fprintf(stderr, "tiltsim: warning: %s\n", warning.c_str());
  }
  const std::string& out = checked.output;
  warn_if_large(scenario, out);
  SignalCleanup cleanup;  // declared first, so disarmed only after `file` removed its temporary
  if (!options.dump_config_path.empty()) {
    const std::string text =
        effective_config_yaml(options.scenario_path, options.overrides, dump_header(options));
    OutputFile dump(options.dump_config_path);  // one that cannot be opened: OutputError, exit 2
    try {
      write_text(dump, text, cleanup);
    } catch (const OutputError& e) {  // opened, but writing failed (disk full, ...): exit 1
      std::fprintf(stderr, "tiltsim: error: %s\n", e.what());
      return ExitCode::kFailure;
    }
  }
  OutputFile file(out);
  cleanup.arm(file.temp_path());
  try {
    CsvWriter writer(file.get(), out);
    TimeseriesSink sink(writer, std::holds_alternative<ClosedLoop>(scenario.control),
                        actuator_model_active(scenario.vehicle.actuators), scenario.wind.enabled,
                        scenario.output.measured);
    ProgressLine progress("tiltsim: " + printable(scenario.name),
                          options.progress && !options.quiet);
    const auto start = std::chrono::steady_clock::now();
    const RunResult result = simulate(
        scenario, sink, [&progress](double t, double duration) { progress.update(t, duration); });
    const double wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.clear();
    writer.flush();
    file.commit();
    cleanup.release(file.temp_path());
    if (summary_format) {
      write_file(options.summary_path,
                 format_run_summary(run_summary_fields(scenario, result, wall_time, hash),
                                    *summary_format),
                 cleanup);
    }
    if (!options.quiet) print_summary(scenario, result, out);
    if (result.failure) {
      const RunFailure& f = *result.failure;
      // The last row actually written (with output.every > 1 it is before t_end).
      const std::string kept = result.t_last_row ? fmt::format("the rows up to t = {} s are in {}",
                                                               *result.t_last_row, out)
                                                 : fmt::format("{} holds the header only", out);
      std::fprintf(stderr, "tiltsim: error: run failed at t = %s s: %s; %s\n",
                   fmt::format("{}", f.t).c_str(), describe(f).c_str(), kept.c_str());
      return ExitCode::kFailure;
    }
  } catch (const OutputError& e) {  // the output opened, but writing it failed (disk full, ...)
    std::fprintf(stderr, "tiltsim: error: %s\n", printable(e.what()).c_str());
    return ExitCode::kFailure;
  }
  return ExitCode::kOk;
}

}  // namespace

CLI::App* add_run_subcommand(CLI::App& app, RunArguments& args) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scenario and write its CSV time series");
  add_run_options(*cmd, args);
  cmd->footer(help_footer({
      {"Output",
       {"The CSV time series; on stderr a summary line at the end (steps, final position error,",
        "largest attitude errors), a progress line on a terminal and warnings. Exit 1 if the",
        "run diverges (the rows so far are kept), 2 for bad input (nothing written)."}},
      examples({"tiltsim run scenarios/paper_pitch18.yaml -o run.csv --summary run.yaml",
                "tiltsim run scenarios/hover.yaml -o rk4.csv --integrator rk4 --dt 0.0005",
                "tiltsim run scenarios/paper_pitch18.yaml -o stiff.csv --set gains.kp_theta=2500"}),
  }));
  return cmd;
}

ExitCode run_command(const RunOptions& options) {
  return report_errors([&options] { return run(options); });
}

}  // namespace tiltsim::cli
