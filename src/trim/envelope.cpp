#include "tiltsim/trim/envelope.hpp"

#include <cmath>

namespace tiltsim {
namespace {

// The envelope needs feasibility only, not where exactly the boundary lies along each ray: a
// coarse resolution saves most of the solver runs an infeasible attitude costs.
constexpr TrimSearch kEnvelopeSearch{1e-3};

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
                                            const TrimLimits& limits, TiltCoupling coupling) {
  const std::vector<double> axis = envelope_axis(grid);
  std::vector<EnvelopePoint> points;
  points.reserve(axis.size() * axis.size());
  for (const double roll_deg : axis) {
    for (const double pitch_deg : axis) {
      const EulerAngles attitude{deg_to_rad(roll_deg), deg_to_rad(pitch_deg), 0.0};
      points.push_back(
          {roll_deg, pitch_deg, solve_trim(vehicle, attitude, limits, kEnvelopeSearch, coupling)});
    }
  }
  return points;
}

}  // namespace tiltsim
