#include "envelope_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "help_text.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/envelope_csv.hpp"
#include "tiltsim/io/output_file.hpp"
#include "tiltsim/trim/independent_trim.hpp"

namespace tiltsim::cli {

CLI::App* add_envelope_subcommand(CLI::App& app, EnvelopeOptions& options) {
  CLI::App* cmd = app.add_subcommand("envelope", "Tabulate the trims over a roll-pitch grid (CSV)");
  cmd->add_option("vehicle", options.vehicle_path, "Vehicle YAML file")->required();
  cmd->add_option("--step-deg", options.step_deg, "Grid step [deg] (default 1)");
  cmd->add_option("--max-deg", options.max_deg,
                  "Roll and pitch run from -MAX to MAX [deg], MAX in (0, 90) (default 60)");
  std::vector<std::string> couplings;
  for (const auto& entry : kTiltCouplingNames) couplings.emplace_back(entry.name);
  cmd->add_option("--tilts", options.tilts,
                  "paired: theta3 = -theta1, theta4 = -theta2 (default) | independent: four tilts")
      ->check(CLI::IsMember(couplings));
  cmd->add_option("-o,--output", options.output_path,
                  "Output CSV (default: envelope.csv here; '-' for stdout)");
  cmd->footer(help_footer({
      {"Output",
       {"One CSV row per attitude of the grid: which attitudes can be held, and their trims;",
        "on stderr how many can be held. scripts/plot_envelope.py draws it."}},
      examples({"tiltsim envelope configs/vehicle.yaml --step-deg 5 -o envelope.csv",
                "tiltsim envelope configs/vehicle_actuated.yaml --tilts independent -o env.csv"}),
  }));
  return cmd;
}

ExitCode envelope_command(const EnvelopeOptions& options) {
  const Vehicle vehicle = load_vehicle(options.vehicle_path);
  if (!(options.max_deg > 0.0 && options.max_deg < kAttitudeDomainDeg)) {
    throw InputError(fmt::format("--max-deg: must lie in (0, {}) (got {})", kAttitudeDomainDeg,
                                 options.max_deg));
  }
  // At most 1001 values per axis (a million attitudes).
  if (!(options.step_deg > 0.0) || !std::isfinite(options.step_deg) ||
      options.max_deg / options.step_deg > 500.0) {
    throw InputError(
        fmt::format("--step-deg: must be > 0 and at least --max-deg / 500 = {} (got {})",
                    options.max_deg / 500.0, options.step_deg));
  }
  const std::optional<TiltCoupling> coupling = tilt_coupling_from_name(options.tilts);
  if (!coupling) throw InputError(fmt::format("--tilts: unknown coupling '{}'", options.tilts));
  EnvelopeGrid grid;
  grid.max_deg = options.max_deg;
  grid.step_deg = options.step_deg;
  const std::vector<EnvelopePoint> points =
      compute_envelope(vehicle, grid, trim_limits(vehicle), *coupling);
  OutputFile file(options.output_path);  // one that cannot be opened: OutputError, kBadInput
  try {
    CsvWriter writer(file.get(), options.output_path);
    write_envelope(points, writer);
    writer.flush();
    file.commit();
  } catch (const OutputError& e) {  // opened, but writing failed (disk full, ...)
    std::fprintf(stderr, "tiltsim: error: %s\n", e.what());
    return ExitCode::kFailure;
  }
  long feasible = 0;
  for (const EnvelopePoint& p : points) feasible += p.result.trim ? 1 : 0;
  std::fprintf(stderr, "tiltsim: envelope: %ld of %zu attitudes can be held -> %s\n", feasible,
               points.size(), options.output_path == "-" ? "stdout" : options.output_path.c_str());
  return ExitCode::kOk;
}

}  // namespace tiltsim::cli
