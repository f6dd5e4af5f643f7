// The trim envelope (trim/envelope.hpp) as CSV, one row per attitude:
//   roll_deg,pitch_deg,feasible,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,tilt4_deg,residual,failure
// feasible is 1 or 0; w_i [rad/s] and tilt_i [deg] are the trim (nan where there is none);
// residual is the trim's relative residual (trim.hpp; nan where there is none); failure is 0 when
// feasible, else 1 = no equilibrium, 2 = a tilt limit, 3 = a speed limit (TrimFailure).
#pragma once

#include <string>
#include <vector>

#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/trim/envelope.hpp"

namespace tiltsim {

std::vector<std::string> envelope_columns();

void write_envelope(const std::vector<EnvelopePoint>& points, CsvWriter& writer);

}  // namespace tiltsim
