#include "config/model_keys.hpp"

#include <fmt/format.h>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"

namespace tiltsim {

using config::SectionReader;

void read_actuator_keys(SectionReader& m, ActuatorParams& a) {
  if (m.has("rotor_speed_limits")) {
    const config::Interval r = m.interval("rotor_speed_limits");
    a.min_rotor_speed = r.min;
    a.max_rotor_speed = r.max;
  }
  if (m.has("motor_time_constant")) a.motor_time_constant = m.number("motor_time_constant");
  if (m.has("tilt_limits_deg")) {
    const config::Interval r = m.interval("tilt_limits_deg");
    a.min_tilt = deg_to_rad(r.min);
    a.max_tilt = deg_to_rad(r.max);
  }
  if (m.has("tilt_rate_limit_deg_s"))
    a.max_tilt_rate = deg_to_rad(m.number("tilt_rate_limit_deg_s"));
  if (m.has("servo_time_constant")) a.servo_time_constant = m.number("servo_time_constant");
  if (m.has("rotor_inertia")) a.rotor_inertia = m.number("rotor_inertia");
}

void read_sim_model_keys(SectionReader& m, SimSettings& s) {
  if (m.has("model")) s.model = m.enumerator("model", kDynamicsModelNames);
  if (m.has("ground")) s.ground = m.boolean("ground");
}

RotorVector tilts_to_radians(const RotorVector& deg) {
  RotorVector rad;
  for (int i = 0; i < kNumRotors; ++i) rad[i] = deg_to_rad(deg[i]);
  return rad;
}

void read_initial_actuator_keys(SectionReader& m, ActuatorValues& a) {
  if (m.has("rotor_speeds")) a.rotor_speeds = m.vector4("rotor_speeds");
  if (m.has("tilt_deg")) a.tilts = tilts_to_radians(m.vector4("tilt_deg"));
}

void check_initial_above_ground(const YamlValue& initial, const Scenario& scenario) {
  if (!scenario.sim.ground || scenario.initial.p_WB.z() >= 0.0) return;
  MapReader m(initial);
  m.required("position")
      .fail(fmt::format("z must be >= 0 with sim.ground: true, the ground is at z = 0 (got {})",
                        scenario.initial.p_WB.z()));
}

}  // namespace tiltsim
