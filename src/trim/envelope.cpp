#include "tiltsim/trim/envelope.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {
namespace {

// The envelope needs feasibility only, not where exactly the boundary lies along each ray: a
// coarse resolution saves most of the solver runs an infeasible attitude costs.
constexpr TrimSearch kEnvelopeSearch{1e-3};
constexpr std::size_t kEnvelopeColumns = 13;

double failure_code(const TrimResult& r) {
  if (r.trim) return 0.0;
  switch (r.infeasible->failure) {
    case TrimFailure::kTiltLimit:
      return 2.0;
    case TrimFailure::kSpeedLimit:
      return 3.0;
    case TrimFailure::kNoEquilibrium:
      return 1.0;
  }
  unreachable();
}

}  // namespace

std::vector<double> envelope_axis(const EnvelopeGrid& grid) {
  const long k_max = static_cast<long>(std::floor(grid.max_deg / grid.step_deg * (1.0 + 1e-12)));
  std::vector<double> axis;
  for (long k = -k_max; k <= k_max; ++k) {
    // Rounded to 1e-9 deg so that e.g. 3 * 0.1 reads 0.3, not 0.30000000000000004.
    axis.push_back(std::round(static_cast<double>(k) * grid.step_deg * 1e9) / 1e9);
  }
  return axis;
}

std::vector<EnvelopePoint> compute_envelope(const Vehicle& vehicle, const EnvelopeGrid& grid,
                                            const TrimLimits& limits) {
  const std::vector<double> axis = envelope_axis(grid);
  std::vector<EnvelopePoint> points;
  points.reserve(axis.size() * axis.size());
  for (const double roll_deg : axis) {
    for (const double pitch_deg : axis) {
      const EulerAngles attitude{deg_to_rad(roll_deg), deg_to_rad(pitch_deg), 0.0};
      points.push_back(
          {roll_deg, pitch_deg, solve_trim(vehicle, attitude, limits, kEnvelopeSearch)});
    }
  }
  return points;
}

std::vector<std::string> envelope_columns() {
  return {"roll_deg",  "pitch_deg", "feasible",  "w1",        "w2",       "w3",     "w4",
          "tilt1_deg", "tilt2_deg", "tilt3_deg", "tilt4_deg", "residual", "failure"};
}

void write_envelope(const std::vector<EnvelopePoint>& points, CsvWriter& writer) {
  writer.header(envelope_columns());
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  for (const EnvelopePoint& p : points) {
    // Where there is no trim, its columns are nan (the actuators of a default ActuatorValues are
    // never written).
    const bool feasible = p.result.trim.has_value();
    const ActuatorValues u = feasible ? p.result.trim->actuators : ActuatorValues{};
    auto value = [&](double x) { return feasible ? x : kNone; };
    const std::array<double, kEnvelopeColumns> row = {
        p.roll_deg,
        p.pitch_deg,
        feasible ? 1.0 : 0.0,
        value(u.rotor_speeds[0]),
        value(u.rotor_speeds[1]),
        value(u.rotor_speeds[2]),
        value(u.rotor_speeds[3]),
        value(rad_to_deg(u.tilts[0])),
        value(rad_to_deg(u.tilts[1])),
        value(rad_to_deg(u.tilts[2])),
        value(rad_to_deg(u.tilts[3])),
        feasible ? p.result.trim->relative_residual : kNone,
        failure_code(p.result)};
    writer.row(row.data(), row.size());
  }
}

}  // namespace tiltsim
