#include "tiltsim/io/timeseries.hpp"

#include <array>

namespace tiltsim {
namespace {
constexpr std::size_t kStateColumns = 21;
constexpr std::size_t kReferenceColumns = 6;
constexpr std::size_t kCommandColumns = 8;
constexpr std::size_t kWindColumns = 3;
constexpr std::size_t kMeasuredColumns = 12;
}  // namespace

std::vector<std::string> timeseries_columns(bool closed_loop, bool commands, bool wind,
                                            bool measured) {
  std::vector<std::string> columns = {
      "t", "x", "y",  "z",  "vx", "vy", "vz",        "roll_deg",  "pitch_deg", "yaw_deg",  "p",
      "q", "r", "w1", "w2", "w3", "w4", "tilt1_deg", "tilt2_deg", "tilt3_deg", "tilt4_deg"};
  if (closed_loop) {
    for (const char* c :
         {"x_ref", "y_ref", "z_ref", "roll_ref_deg", "pitch_ref_deg", "yaw_ref_deg"})
      columns.emplace_back(c);
  }
  if (commands) {
    for (const char* c : {"w1_cmd", "w2_cmd", "w3_cmd", "w4_cmd", "tilt1_cmd_deg", "tilt2_cmd_deg",
                          "tilt3_cmd_deg", "tilt4_cmd_deg"})
      columns.emplace_back(c);
  }
  if (wind) {
    for (const char* c : {"wind_x", "wind_y", "wind_z"}) columns.emplace_back(c);
  }
  if (measured) {
    for (const char* c :
         {"x_meas", "y_meas", "z_meas", "vx_meas", "vy_meas", "vz_meas", "roll_meas_deg",
          "pitch_meas_deg", "yaw_meas_deg", "p_meas", "q_meas", "r_meas"})
      columns.emplace_back(c);
  }
  return columns;
}

TimeseriesSink::TimeseriesSink(CsvWriter& writer, bool closed_loop, bool commands, bool wind,
                               bool measured)
    : writer_(writer),
      closed_loop_(closed_loop),
      commands_(commands),
      wind_(wind),
      measured_(measured) {
  writer_.header(timeseries_columns(closed_loop_, commands_, wind_, measured_));
}

void TimeseriesSink::write(const Sample& sample) {
  const State& s = *sample.state;
  const ActuatorValues& u = *sample.applied;
  const EulerAngles e = euler_from_quaternion(s.q_WB);
  std::array<double,
             kStateColumns + kReferenceColumns + kCommandColumns + kWindColumns + kMeasuredColumns>
      v = {sample.t,
           s.p_WB.x(),
           s.p_WB.y(),
           s.p_WB.z(),
           s.v_WB.x(),
           s.v_WB.y(),
           s.v_WB.z(),
           rad_to_deg(e.roll),
           rad_to_deg(e.pitch),
           rad_to_deg(e.yaw),
           s.w_WB_B.x(),
           s.w_WB_B.y(),
           s.w_WB_B.z(),
           u.rotor_speeds[0],
           u.rotor_speeds[1],
           u.rotor_speeds[2],
           u.rotor_speeds[3],
           rad_to_deg(u.tilts[0]),
           rad_to_deg(u.tilts[1]),
           rad_to_deg(u.tilts[2]),
           rad_to_deg(u.tilts[3])};
  std::size_t count = kStateColumns;
  if (closed_loop_ && sample.reference != nullptr) {
    const ReferenceSample& r = *sample.reference;
    v[count++] = r.p.x();
    v[count++] = r.p.y();
    v[count++] = r.p.z();
    v[count++] = rad_to_deg(r.attitude.roll);
    v[count++] = rad_to_deg(r.attitude.pitch);
    v[count++] = rad_to_deg(wrap_angle(r.attitude.yaw));
  }
  if (commands_ && sample.command != nullptr) {
    for (int i = 0; i < kNumRotors; ++i) v[count++] = sample.command->rotor_speeds[i];
    for (int i = 0; i < kNumRotors; ++i) v[count++] = rad_to_deg(sample.command->tilts[i]);
  }
  if (wind_ && sample.wind_W != nullptr) {
    for (int i = 0; i < 3; ++i) v[count++] = (*sample.wind_W)[i];
  }
  if (measured_) {
    const State& m = sample.measured != nullptr ? *sample.measured : s;
    const EulerAngles em = euler_from_quaternion(m.q_WB);
    const double measured[kMeasuredColumns] = {
        m.p_WB.x(),         m.p_WB.y(),   m.p_WB.z(),          m.v_WB.x(),
        m.v_WB.y(),         m.v_WB.z(),   rad_to_deg(em.roll), rad_to_deg(em.pitch),
        rad_to_deg(em.yaw), m.w_WB_B.x(), m.w_WB_B.y(),        m.w_WB_B.z()};
    for (const double x : measured) v[count++] = x;
  }
  writer_.row(v.data(), count);
}

}  // namespace tiltsim
