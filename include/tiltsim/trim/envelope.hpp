// The trim envelope: for a grid of roll and pitch, whether the vehicle can hover there at rest
// (trim.hpp) and the trim if it can. Written as CSV, one row per attitude:
//   roll_deg,pitch_deg,feasible,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,residual,failure
// feasible is 1 or 0; w_i [rad/s] and tilt_i [deg] are the trim (nan where there is none);
// residual is the trim's relative residual (trim.hpp; nan where there is none); failure is 0 when
// feasible, else 1 = no equilibrium, 2 = a tilt limit, 3 = a speed limit (TrimFailure).
#pragma once

#include <string>
#include <vector>

#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/trim/trim.hpp"
#include "tiltsim/model/vehicle.hpp"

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
std::vector<EnvelopePoint> compute_envelope(const Vehicle& vehicle, const EnvelopeGrid& grid,
                                            const TrimLimits& limits = {});

std::vector<std::string> envelope_columns();

void write_envelope(const std::vector<EnvelopePoint>& points, CsvWriter& writer);

}  // namespace tiltsim
