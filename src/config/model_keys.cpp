#include "config/model_keys.hpp"

#include <fmt/format.h>

#include "config/checks.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"

namespace tiltsim {
namespace {

struct Range {
  double min = 0.0;
  double max = 0.0;
};

// A [min, max] pair with min < max.
Range read_range(const YamlValue& v) {
  if (!v.node.IsSequence()) v.fail("expected [min, max], a sequence of two numbers");
  if (v.node.size() != 2)
    v.fail(fmt::format("expected [min, max], two numbers, got {}", v.node.size()));
  const std::vector<YamlValue> items = v.as_sequence();
  const Range r{items[0].as_double(), items[1].as_double()};
  if (!(r.min < r.max)) v.fail(fmt::format("min must be < max (got [{}, {}])", r.min, r.max));
  return r;
}

}  // namespace

void read_actuator_keys(MapReader& m, ActuatorParams& a) {
  if (m.has("rotor_speed_limits")) {
    const YamlValue v = m.optional("rotor_speed_limits");
    const Range r = read_range(v);
    if (r.min < 0.0) v.fail(fmt::format("min must be >= 0 rad/s (got {})", r.min));
    a.min_rotor_speed = r.min;
    a.max_rotor_speed = r.max;
  }
  if (m.has("motor_time_constant"))
    a.motor_time_constant = non_negative(m.optional("motor_time_constant"));
  if (m.has("tilt_limits_deg")) {
    const YamlValue v = m.optional("tilt_limits_deg");
    const Range r = read_range(v);
    if (!(r.min > -kTiltDomainDeg && r.max < kTiltDomainDeg)) {
      v.fail(fmt::format("must lie in (-{2}, {2}) degrees (got [{0}, {1}])", r.min, r.max,
                         kTiltDomainDeg));
    }
    a.min_tilt = deg_to_rad(r.min);
    a.max_tilt = deg_to_rad(r.max);
  }
  if (m.has("tilt_rate_limit_deg_s")) {
    const YamlValue v = m.optional("tilt_rate_limit_deg_s");
    const double rate = v.as_double();
    if (!(rate > 0.0))
      v.fail(fmt::format("must be > 0 deg/s (got {}); leave the key out for no limit", rate));
    a.max_tilt_rate = deg_to_rad(rate);
  }
  if (m.has("servo_time_constant"))
    a.servo_time_constant = non_negative(m.optional("servo_time_constant"));
  if (m.has("rotor_inertia")) a.rotor_inertia = non_negative(m.optional("rotor_inertia"));
}

void read_sim_model_keys(MapReader& m, SimSettings& s) {
  if (m.has("model")) {
    const YamlValue v = m.optional("model");
    const auto parsed = dynamics_model_from_name(v.as_string());
    if (!parsed)
      v.fail(fmt::format("unknown model '{}' (expected: {})", v.as_string(),
                         enum_name_list(kDynamicsModelNames)));
    s.model = *parsed;
  }
  if (m.has("ground")) s.ground = m.optional("ground").as_bool();
}

void read_initial_actuator_keys(MapReader& m, ActuatorValues& a) {
  if (m.has("rotor_speeds")) a.rotor_speeds = rotor_speeds(m.optional("rotor_speeds"));
  if (m.has("tilt_deg")) a.tilts = tilts_from_degrees(m.optional("tilt_deg"));
}

void check_initial_above_ground(const YamlValue& initial, const Scenario& scenario) {
  if (!scenario.sim.ground || scenario.initial.p_WB.z() >= 0.0) return;
  MapReader m(initial);
  m.required("position")
      .fail(fmt::format("z must be >= 0 with sim.ground: true, the ground is at z = 0 (got {})",
                        scenario.initial.p_WB.z()));
}

}  // namespace tiltsim
