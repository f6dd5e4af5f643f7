// The trim envelope: for a grid of roll and pitch, whether the vehicle can hover there at rest
// (trim.hpp) and the trim if it can. Written as CSV by io/envelope_csv.hpp.
#pragma once

#include <string>
#include <vector>

#include "tiltsim/model/vehicle.hpp"
#include "tiltsim/trim/independent_trim.hpp"
#include "tiltsim/trim/trim.hpp"

namespace tiltsim {

// Roll and pitch each take the values k * step_deg for the integers k with |k step_deg| <= max_deg.
struct EnvelopeGrid {
  double max_deg = 60.0;  // [deg] in (0, 90)
  double step_deg = 1.0;  // [deg] > 0
};

// The grid's values [deg], ascending, symmetric about 0.
std::vector<double> envelope_axis(const EnvelopeGrid& grid);

struct EnvelopePoint {
  double roll_deg = 0.0;   // [deg]
  double pitch_deg = 0.0;  // [deg]
  TrimResult result;       // the nearest attitude is not searched for (TrimSearch resolution 1e-3)
};

// Every (roll, pitch) of the grid, roll in the outer loop; yaw 0 (the trim does not depend on it).
// `coupling`: paired tilts (trim.hpp) or four independent tilts (independent_trim.hpp).
std::vector<EnvelopePoint> compute_envelope(const Vehicle& vehicle, const EnvelopeGrid& grid,
                                            const TrimLimits& limits = {},
                                            TiltCoupling coupling = TiltCoupling::kPaired);

}  // namespace tiltsim
