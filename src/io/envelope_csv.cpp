#include "tiltsim/io/envelope_csv.hpp"

#include <array>
#include <limits>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {
namespace {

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
