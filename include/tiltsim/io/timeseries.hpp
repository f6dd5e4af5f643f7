// The CSV time series: pinned columns, then the reference columns of a closed-loop run, then the
// commanded actuator values when an actuator model is active (actuator_model_active()).
//   t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg..tilt4_deg
//   [,x_ref,y_ref,z_ref,roll_ref_deg,pitch_ref_deg,yaw_ref_deg]
//   [,w1_cmd,w2_cmd,w3_cmd,w4_cmd,tilt1_cmd_deg,tilt2_cmd_deg,tilt3_cmd_deg,tilt4_cmd_deg]
//   [,wind_x,wind_y,wind_z]
//   [,x_meas,y_meas,z_meas,vx_meas,vy_meas,vz_meas,roll_meas_deg,pitch_meas_deg,yaw_meas_deg,
//    p_meas,q_meas,r_meas]
// w1..w4 and tilt1_deg..tilt4_deg are the actual values; the _cmd columns what was asked for;
// the wind columns (environment.wind given) the wind over [t, t + dt), world frame, m/s;
// the _meas columns (output.measured) the controller's last sample (feedback.hpp; without
// feedback: the true state).
// SI units unless the name ends in _deg; yaw wrapped to (-180, 180].
#pragma once

#include <string>
#include <vector>

#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace tiltsim {

std::vector<std::string> timeseries_columns(bool closed_loop, bool commands = false,
                                            bool wind = false, bool measured = false);

class TimeseriesSink : public SampleSink {
 public:
  TimeseriesSink(CsvWriter& writer, bool closed_loop, bool commands = false, bool wind = false,
                 bool measured = false);
  void write(const Sample& sample) override;

 private:
  CsvWriter& writer_;
  bool closed_loop_;
  bool commands_;
  bool wind_;
  bool measured_;
};

}  // namespace tiltsim
