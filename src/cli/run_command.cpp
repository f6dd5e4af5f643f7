#include "run_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>

#include "help_text.hpp"
#include "progress.hpp"
#include "run_arguments.hpp"
#include "signal_cleanup.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/version.hpp"
#include "tiltsim/io/csv_writer.hpp"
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

// Writes `text` to `path` atomically (OutputFile); throws OutputError.
void write_file(const std::string& path, const std::string& text) {
  OutputFile file(path);
  if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size()) {
    throw OutputError(fmt::format("{}: write failed", path));
  }
  file.commit();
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
  std::fprintf(stderr, "%s\n", line.c_str());
}

// Warns before a run whose CSV would exceed about 1 GB (output_estimate.hpp).
void warn_if_large(const Scenario& scenario, const std::string& out) {
  const RunSize size = estimate_run_size(scenario);
  if (size.bytes <= kLargeOutputBytes) return;
  std::fprintf(stderr,
               "tiltsim: warning: %s will be about %.3g GB (%ld rows of %ld steps); raise "
               "output.every to write fewer rows\n",
               out == "-" ? "stdout" : out.c_str(), size.bytes / 1e9, size.rows, size.steps);
}

// The run; throws InputError for bad input and OutputError for an output that cannot be opened
// (report_errors makes both kBadInput).
ExitCode run(const RunOptions& options) {
  std::optional<SummaryFormat> summary_format;
  if (!options.summary_path.empty()) {
    summary_format = summary_format_for_path(options.summary_path);
    if (!summary_format) {
      throw InputError(fmt::format("--summary {}: unknown format (name it {})",
                                   options.summary_path,
                                   enum_name_list(kSummaryFormatExtensions, ", ", " or ")));
    }
  }
  const Scenario scenario = load_scenario(options.scenario_path, options.overrides);
  for (const std::string& warning : actuator_step_warnings(
           scenario.vehicle.actuators, scenario.sim.dt, scenario.sim.integrator)) {
    std::fprintf(stderr, "tiltsim: warning: %s\n", warning.c_str());
  }
  const std::string out =
      options.output_path.empty() ? scenario.name + ".csv" : options.output_path;
  warn_if_large(scenario, out);
  SignalCleanup cleanup;  // declared first, so disarmed only after `file` removed its temporary
  if (!options.dump_config_path.empty()) {
    write_file(
        options.dump_config_path,
        effective_config_yaml(options.scenario_path, options.overrides, dump_header(options)));
  }
  OutputFile file(out);
  cleanup.arm(file.temp_path());
  try {
    CsvWriter writer(file.get(), out);
    TimeseriesSink sink(writer, std::holds_alternative<ClosedLoop>(scenario.control),
                        actuator_model_active(scenario.vehicle.actuators),
                        scenario.output.measured);
    ProgressLine progress("tiltsim: " + scenario.name, options.progress && !options.quiet);
    const auto start = std::chrono::steady_clock::now();
    const RunResult result = simulate(
        scenario, sink, [&progress](double t, double duration) { progress.update(t, duration); });
    const double wall_time =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.clear();
    writer.flush();
    file.commit();
    if (summary_format) {
      write_file(
          options.summary_path,
          format_run_summary(run_summary_fields(scenario, result, wall_time), *summary_format));
    }
    if (!options.quiet) print_summary(scenario, result, out);
    if (result.failure) {
      const RunFailure& f = *result.failure;
      std::fprintf(stderr,
                   "tiltsim: error: run failed at t = %s s: %s; the rows up to t = %s s are in "
                   "%s\n",
                   fmt::format("{}", f.t).c_str(), describe(f).c_str(),
                   fmt::format("{}", result.t_end).c_str(), out.c_str());
      return ExitCode::kFailure;
    }
  } catch (const OutputError& e) {  // the output opened, but writing it failed (disk full, ...)
    std::fprintf(stderr, "tiltsim: error: %s\n", e.what());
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
