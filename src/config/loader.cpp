#include "tiltsim/config/loader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "config/feedback_keys.hpp"
#include "config/key_tables.hpp"
#include "config/model_keys.hpp"
#include "config/scenario_document.hpp"
#include "config/section_reader.hpp"
#include "config/yaml_reader.hpp"
#include "tiltsim/config/overrides.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/wrench_allocation.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/time_grid.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

namespace tiltsim {
namespace {

using config::SectionReader;

// ---- value checks (the key tables, key_tables.hpp, hold the rest) ---------------------------

// `t` (read from `v` as `spec`, >= 0) after `previous`.
double schedule_time(const YamlValue& v, const config::KeySpec& spec, const double* previous) {
  const double t = config::read_number(v, spec);
  if (previous != nullptr && !(t > *previous)) {
    v.fail(fmt::format("times must be strictly increasing (got {} after {})", t, *previous));
  }
  return t;
}

// ---- sub-files -----------------------------------------------------------------------------

// The `key` section of the scenario: the one an override resolved, else the inline map or the file
// the entry names (scenario_document.hpp). Takes the key from `m` either way. Adds the file the
// section was read from to `input_files` (when not null) unless it is the scenario itself.
YamlValue section(const ScenarioDocument& doc, SectionReader& m, const std::string& key,
                  std::vector<std::string>* input_files) {
  const YamlValue entry = m.take(key);
  const std::optional<YamlValue>& resolved = key == "vehicle" ? doc.vehicle : doc.gains;
  YamlValue value = resolved ? *resolved : load_section(entry, doc.root.file);
  if (input_files != nullptr && value.file != doc.root.file) input_files->push_back(value.file);
  return value;
}

// ---- sections ------------------------------------------------------------------------------

Vehicle read_vehicle(const YamlValue& value) {
  SectionReader m(value, config::kVehicleSection);
  Vehicle v;
  v.mass = m.number("mass");
  v.gravity = m.number("gravity");
  v.arm_length = m.number("arm_length");
  v.inertia = m.vector3("inertia");
  v.thrust_coefficient = m.number("thrust_coefficient");
  v.torque_coefficient = m.number("torque_coefficient");
  if (m.has("linear_drag")) v.linear_drag = m.vector3("linear_drag");
  if (m.has("angular_drag")) v.angular_drag = m.vector3("angular_drag");
  if (m.has("rotor_drag_coefficient"))
    v.rotor_drag_coefficient = m.number("rotor_drag_coefficient");
  read_actuator_keys(m, v.actuators);
  m.finish();
  return v;
}

Gains read_gains(const YamlValue& value) {
  SectionReader m(value, config::kGainsSection);
  Gains g;
  const std::pair<const char*, double*> fields[] = {
      {"kp_x", &g.kp_x},
      {"kd_x", &g.kd_x},
      {"kp_y", &g.kp_y},
      {"kd_y", &g.kd_y},
      {"kp_z", &g.kp_z},
      {"kd_z", &g.kd_z},
      {"kp_phi", &g.kp_phi},
      {"kd_phi", &g.kd_phi},
      {"kp_theta", &g.kp_theta},
      {"kd_theta", &g.kd_theta},
      {"kp_psi", &g.kp_psi},
      {"kd_psi", &g.kd_psi},
      {"kp_phi_h", &g.kp_phi_h},
      {"kd_phi_h", &g.kd_phi_h},
      {"kp_theta_h", &g.kp_theta_h},
      {"kd_theta_h", &g.kd_theta_h},
  };
  for (const auto& [key, field] : fields) *field = m.number(key);
  g.max_attitude_correction = deg_to_rad(m.number("max_attitude_correction_deg"));
  m.finish();
  return g;
}

FullPoseGains read_full_pose_gains(const YamlValue& value) {
  SectionReader m(value, config::kFullPoseGainsSection);
  FullPoseGains g;
  g.kp_position = m.vector3("kp_position");
  g.kd_position = m.vector3("kd_position");
  g.kp_attitude = m.vector3("kp_attitude");
  g.kd_attitude = m.vector3("kd_attitude");
  m.finish();
  return g;
}

// controller: law and hover into `c`. hover is the paper law's operating point; the full-pose law
// has none (it allocates the whole wrench), so a hover key with it is an error, not ignored.
void read_controller(const YamlValue& value, ClosedLoop& c) {
  SectionReader m(value, config::kControllerSection);
  if (m.has("law")) c.law = m.enumerator("law", kControlLawNames);
  if (m.has("hover")) {
    if (c.law == ControlLaw::kFullPose) {
      m.take("hover").fail(
          "applies to law paper only (law full_pose allocates the whole wrench and has no hover "
          "operating point): remove it");
    }
    c.hover = m.enumerator("hover", kHoverModeNames);
  }
  if (m.has("fault_aware")) {
    const YamlValue aware = m.take("fault_aware");
    c.fault_aware = aware.as_bool();
    if (c.fault_aware && c.law != ControlLaw::kFullPose) {
      aware.fail(
          "applies to law full_pose only (the paper law mixes speeds by Eq. (19), with no "
          "allocation to rescale): set controller.law: full_pose or remove it");
    }
  }
  m.finish();
}

// sim.abort (divergence.hpp); each key optional, defaulting to AbortLimits'.
AbortLimits read_abort(const YamlValue& value) {
  SectionReader m(value, config::kAbortSection);
  AbortLimits a = scenario_abort_defaults();
  if (m.has("max_tilt_deg")) a.max_tilt_deg = m.number("max_tilt_deg");
  if (m.has("max_rate")) a.max_rate = m.number("max_rate");
  if (m.has("min_altitude")) a.min_altitude = m.number("min_altitude");
  if (m.has("max_speed")) a.max_speed = m.number("max_speed");
  if (m.has("max_distance")) a.max_distance = m.number("max_distance");
  if (m.has("max_impact_speed")) a.max_impact_speed = m.number("max_impact_speed");
  m.finish();
  return a;
}

SimSettings read_sim(const YamlValue& value) {
  SectionReader m(value, config::kSimSection);
  SimSettings s;
  const YamlValue dt = m.take("dt");
  s.dt = config::read_number(dt, m.spec("dt"));
  const YamlValue duration = m.take("duration");
  s.duration = config::read_number(duration, m.spec("duration"));
  if (s.dt > s.duration)
    dt.fail(fmt::format("must not exceed sim.duration ({} > {})", s.dt, s.duration));
  if (!(s.duration / s.dt <= TimeGrid::kMaxSteps)) {
    duration.fail(fmt::format(
        "too many steps: sim.duration / sim.dt = {} / {} = {:.6g} steps, more than the 2^53 = "
        "{:.0f} a run can count (beyond it two steps would share a time); raise sim.dt or shorten "
        "the run",
        s.duration, s.dt, s.duration / s.dt, TimeGrid::kMaxSteps));
  }
  if (TimeGrid::steps_for(s.dt, s.duration) < 0) {
    duration.fail(fmt::format("must be a whole number of steps of sim.dt (got {} / {} = {})",
                              s.duration, s.dt, s.duration / s.dt));
  }
  if (m.has("integrator")) s.integrator = m.enumerator("integrator", kIntegratorNames);
  read_sim_model_keys(m, s);
  s.abort = m.has("abort") ? read_abort(m.take("abort")) : scenario_abort_defaults();
  m.finish();
  return s;
}

OutputSettings read_output(const YamlValue& value) {
  SectionReader m(value, config::kOutputSection);
  OutputSettings o;
  if (m.has("every")) o.every = m.whole_number("every");
  if (m.has("measured")) o.measured = m.boolean("measured");
  m.finish();
  return o;
}

State read_initial(const YamlValue& value) {
  SectionReader m(value, config::kInitialSection);
  State s;
  if (m.has("position")) s.p_WB = m.vector3("position");
  if (m.has("velocity")) s.v_WB = m.vector3("velocity");
  if (m.has("attitude_deg")) {
    const Eigen::Vector3d deg = m.vector3("attitude_deg");
    s.q_WB = quaternion_from_euler({deg_to_rad(deg[0]), deg_to_rad(deg[1]), deg_to_rad(deg[2])});
  }
  if (m.has("body_rates")) s.w_WB_B = m.vector3("body_rates");
  read_initial_actuator_keys(m, s.actuators);
  m.finish();
  return s;
}

Reference read_reference(const YamlValue& value) {
  SectionReader m(value, config::kReferenceSection);
  std::vector<Waypoint> waypoints;
  for (const YamlValue& item : m.maps("waypoints")) {
    SectionReader w(item, config::kWaypointSection);
    Waypoint wp;
    wp.t =
        schedule_time(w.take("t"), w.spec("t"), waypoints.empty() ? nullptr : &waypoints.back().t);
    wp.position = w.vector3("position");
    w.finish();
    waypoints.push_back(wp);
  }
  std::vector<AttitudeKey> attitude;
  if (m.has("attitude")) {
    for (const YamlValue& item : m.maps("attitude")) {
      SectionReader a(item, config::kAttitudeKeySection);
      AttitudeKey key;
      key.t =
          schedule_time(a.take("t"), a.spec("t"), attitude.empty() ? nullptr : &attitude.back().t);
      if (a.has("roll_deg")) key.attitude.roll = deg_to_rad(a.number("roll_deg"));
      if (a.has("pitch_deg")) key.attitude.pitch = deg_to_rad(a.number("pitch_deg"));
      if (a.has("yaw_deg")) key.attitude.yaw = deg_to_rad(a.number("yaw_deg"));
      a.finish();
      attitude.push_back(key);
    }
  } else {
    attitude.push_back(AttitudeKey{});
  }
  m.finish();
  return Reference(std::move(waypoints), std::move(attitude));
}

// controller.hover = trim: every attitude of the schedule must have a trim; one without is bad
// input, located at its entry of reference.attitude. The scenario stores no schedule: simulate()
// gets it from the same cache (trim_schedule.hpp), so a run computes it once.
void check_trim_schedule(const Vehicle& vehicle, const Reference& reference,
                         const YamlValue& reference_value) {
  try {
    shared_trim_schedule(vehicle, reference.attitude(), trim_limits(vehicle));
  } catch (const TrimScheduleError& e) {
    const YAML::Node entries = reference_value.node["attitude"];
    if (!entries.IsSequence()) reference_value.fail(e.what());
    const YamlValue entry{entries[e.key_index()], reference_value.file,
                          fmt::format("{}.attitude[{}]", reference_value.path, e.key_index())};
    entry.fail(e.what());
  }
}

// controller.law = full_pose: the rest wrench at every attitude of the schedule (body force
// m g R_WB^T e_z, no torque) must be allocatable within the vehicle's limits; an entry where it is
// not is bad input, located at its entry of reference.attitude.
void check_full_pose_schedule(const Vehicle& vehicle, const Reference& reference,
                              const YamlValue& reference_value) {
  const WrenchAllocator allocator(vehicle);
  const std::vector<AttitudeKey>& keys = reference.attitude();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (rest_attitude_feasible(vehicle, allocator, keys[i].attitude)) continue;
    const std::string why = fmt::format(
        "the vehicle cannot hold roll {} deg, pitch {} deg at rest: its weight at this attitude "
        "is not allocatable without saturating the rotor-speed limits [{}, {}] rad/s or the tilt "
        "limits [{}, {}] deg (law full_pose)",
        rad_to_deg(keys[i].attitude.roll), rad_to_deg(keys[i].attitude.pitch),
        vehicle.actuators.min_rotor_speed, vehicle.actuators.max_rotor_speed,
        rad_to_deg(vehicle.actuators.min_tilt), rad_to_deg(vehicle.actuators.max_tilt));
    const YAML::Node entries = reference_value.node["attitude"];
    if (!entries.IsSequence()) reference_value.fail(why);
    const YamlValue entry{entries[i], reference_value.file,
                          fmt::format("{}.attitude[{}]", reference_value.path, i)};
    entry.fail(why);
  }
}

// environment.wind.turbulence: sigma and length_scale given, or MIL-F-8785C from w20 (the
// section's two forms, key_tables.hpp); airspeed defaults to the mean wind speed (wind.hpp).
DrydenSettings read_turbulence(const YamlValue& value, const Eigen::Vector3d& mean_W) {
  SectionReader m(value, config::kTurbulenceSection);
  m.enumerator("model", kTurbulenceModelNames);  // dryden, the one model
  const bool given = m.has("sigma") || m.has("length_scale");
  DrydenSettings d;
  if (given) {
    for (const char* key : {"w20", "altitude"}) {
      if (m.has(key)) m.take(key).fail("not allowed together with sigma and length_scale");
    }
    for (const char* key : {"sigma", "length_scale"}) {
      if (!m.has(key))
        value.fail(
            fmt::format("missing required key: '{}' (sigma and length_scale go together)", key));
    }
    d.sigma = m.vector3("sigma");
    d.length_scale = m.vector3("length_scale");
  } else {
    if (!m.has("w20")) {
      value.fail("missing required key: 'sigma' and 'length_scale', or 'w20' (MIL-F-8785C)");
    }
    const double w20 = m.number("w20");
    const double altitude = m.has("altitude") ? m.number("altitude") : kLowAltitudeMin;
    d = mil_f_8785c_low_altitude(w20, altitude);
  }
  d.airspeed = m.has("airspeed") ? m.number("airspeed") : default_turbulence_airspeed(mean_W);
  m.finish();
  return d;
}

WindSettings read_wind(const YamlValue& value) {
  SectionReader m(value, config::kWindSection);
  WindSettings w;
  w.enabled = true;
  if (m.has("mean")) w.mean = m.vector3("mean");
  if (m.has("gusts")) {
    for (const YamlValue& item : m.maps("gusts")) {
      SectionReader g(item, config::kGustSection);
      Gust gust;
      gust.t = g.number("t");
      gust.duration = g.number("duration");
      gust.amplitude = g.vector3("amplitude");
      g.finish();
      w.gusts.push_back(gust);
    }
  }
  if (m.has("turbulence")) w.turbulence = read_turbulence(m.take("turbulence"), w.mean);
  m.finish();
  return w;
}

WindSettings read_environment(const YamlValue& value) {
  SectionReader m(value, config::kEnvironmentSection);
  WindSettings w;
  if (m.has("wind")) w = read_wind(m.take("wind"));
  m.finish();
  return w;
}

OpenLoop read_open_loop(const YamlValue& value) {
  OpenLoop open_loop;
  for (const YamlValue& item : value.as_sequence()) {
    SectionReader e(item, config::kOpenLoopSection);
    OpenLoopKey key;
    const YamlValue t = e.take("t");
    key.t = schedule_time(t, e.spec("t"),
                          open_loop.schedule.empty() ? nullptr : &open_loop.schedule.back().t);
    if (open_loop.schedule.empty() && key.t != 0.0)
      t.fail(fmt::format("the first entry must be at t = 0 (got {})", key.t));
    key.command.rotor_speeds = e.vector4("rotor_speeds");
    key.command.tilts = tilts_to_radians(e.vector4("tilt_deg"));
    e.finish();
    open_loop.schedule.push_back(key);
  }
  return open_loop;
}

Scenario read_scenario_tree(const ScenarioDocument& doc, std::vector<std::string>* input_files) {
  const YamlValue& root = doc.root;
  SectionReader m(root, config::kScenarioSection);
  Scenario s;
  s.name = std::filesystem::path(root.file).stem().string();
  s.vehicle = read_vehicle(section(doc, m, "vehicle", input_files));
  s.sim = read_sim(m.take("sim"));
  if (m.has("seed")) s.seed = static_cast<std::uint64_t>(m.whole_number("seed"));
  if (m.has("output")) s.output = read_output(m.take("output"));
  if (m.has("initial")) {
    const YamlValue initial = m.take("initial");
    s.initial = read_initial(initial);
    check_initial_above_ground(initial, s);
  }
  // A start outside sim.abort would stop the run at its first step: it is bad input.
  if (const auto failure = divergence(s.initial, 0.0, s.sim.abort)) {
    (m.has("initial") ? m.take("initial") : root)
        .fail(fmt::format("the initial state is outside sim.abort: {}", describe(*failure)));
  }

  if (m.has("environment")) s.wind = read_environment(m.take("environment"));

  const bool has_open_loop = m.has("open_loop");
  for (const std::string_view closed_key : config::kClosedLoopOnly) {
    if (has_open_loop && m.has(closed_key)) {
      m.take(closed_key)
          .fail(
              "not allowed together with open_loop (a scenario is closed "
              "loop with gains and reference, or open loop)");
    }
  }
  if (has_open_loop) {
    s.control = read_open_loop(m.take("open_loop"));
  } else {
    if (!m.has("reference") && !m.has("gains")) {
      root.fail("missing required key: 'reference' and 'gains' (closed loop) or 'open_loop'");
    }
    ClosedLoop c;
    // The law first: it chooses the form of the gains.
    if (m.has("controller")) read_controller(m.take("controller"), c);
    if (c.law == ControlLaw::kFullPose) {
      c.full_pose_gains = read_full_pose_gains(section(doc, m, "gains", input_files));
    } else {
      c.gains = read_gains(section(doc, m, "gains", input_files));
    }
    const YamlValue reference = m.take("reference");
    c.reference = read_reference(reference);
    if (c.hover == HoverMode::kTrim) check_trim_schedule(s.vehicle, c.reference, reference);
    if (c.law == ControlLaw::kFullPose) check_full_pose_schedule(s.vehicle, c.reference, reference);
    s.control = std::move(c);
    if (m.has("feedback")) s.feedback = read_feedback(m.take("feedback"), s.sim);
  }
  if (s.output.measured && has_open_loop) {
    m.take("output").fail("measured: true needs a closed loop (an open loop measures nothing)");
  }
  if (m.has("faults")) s.faults = read_faults(m.maps("faults"));
  m.finish();
  return s;
}

}  // namespace

ScenarioDocument load_scenario_document(const std::string& path,
                                        const std::vector<Override>& overrides) {
  ScenarioDocument doc = load_scenario_document(path);
  apply_overrides(doc, overrides);
  return doc;
}

Scenario read_scenario(const ScenarioDocument& doc, std::vector<std::string>* input_files) {
  if (input_files != nullptr) input_files->assign({doc.root.file});
  try {
    return read_scenario_tree(doc, input_files);
  } catch (const KeyPathError& e) {
    if (doc.overrides.empty()) throw;
    throw attribute_error(e, doc.overrides);
  }
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  return read_scenario(load_scenario_document(path, overrides));
}

LoadedScenario load_scenario_and_inputs(const std::string& path,
                                        const std::vector<Override>& overrides) {
  LoadedScenario loaded;
  loaded.scenario = read_scenario(load_scenario_document(path, overrides), &loaded.input_files);
  return loaded;
}

std::string effective_config_yaml(const std::string& path, const std::vector<Override>& overrides,
                                  const std::vector<std::string>& header_comment) {
  return effective_config_yaml(load_scenario_document(path, overrides), header_comment);
}

Vehicle load_vehicle(const std::string& path) {
  return read_vehicle(load_yaml_file(path, "vehicle"));
}

Gains load_gains(const std::string& path) { return read_gains(load_yaml_file(path, "gains")); }

Scenario load_scenario_text(std::string_view text, const std::string& virtual_path) {
  return read_scenario(ScenarioDocument{parse_yaml_text(text, virtual_path, ""), {}, {}, {}});
}

Vehicle load_vehicle_text(std::string_view text, const std::string& virtual_path) {
  return read_vehicle(parse_yaml_text(text, virtual_path, "vehicle"));
}

Gains load_gains_text(std::string_view text, const std::string& virtual_path) {
  return read_gains(parse_yaml_text(text, virtual_path, "gains"));
}

namespace {

ConfigKind detect_kind(const YamlValue& root) {
  if (!root.is_map()) root.fail("expected a map (a scenario, vehicle or gains file)");
  const MapReader m(root);
  if (m.has("sim")) return ConfigKind::kScenario;
  if (m.has("mass")) return ConfigKind::kVehicle;
  if (m.has("kp_phi")) return ConfigKind::kGains;
  if (m.has("kp_attitude")) return ConfigKind::kGainsFullPose;
  root.fail(
      "cannot tell what this file is: a scenario has 'sim', a vehicle 'mass', gains 'kp_phi', "
      "full-pose gains 'kp_attitude'");
}

// Validates an already parsed document as what it is; vehicle and gains documents are named by
// their key prefix, as load_vehicle() and load_gains() name them.
ConfigKind validate_root(const YamlValue& root) {
  const ConfigKind kind = detect_kind(root);
  switch (kind) {
    case ConfigKind::kScenario:
      read_scenario(ScenarioDocument{root, {}, {}, {}});
      break;
    case ConfigKind::kVehicle:
      read_vehicle({root.node, root.file, "vehicle"});
      break;
    case ConfigKind::kGains:
      read_gains({root.node, root.file, "gains"});
      break;
    case ConfigKind::kGainsFullPose:
      read_full_pose_gains({root.node, root.file, "gains"});
      break;
  }
  return kind;
}

}  // namespace

ConfigKind detect_config_kind(const std::string& path) {
  return detect_kind(load_yaml_file(path, ""));
}

ConfigKind validate_config_file(const std::string& path) {
  return validate_root(load_yaml_file(path, ""));
}

ConfigKind validate_config_text(std::string_view text, const std::string& virtual_path) {
  return validate_root(parse_yaml_text(text, virtual_path, ""));
}

}  // namespace tiltsim
