// Strict reading of the model-fidelity keys, called by loader.cpp's section readers on their
// SectionReader (the keys' entries are in key_tables.hpp; same located errors,
// "FILE:LINE:COL: key.path: what is wrong").
//   vehicle: rotor_speed_limits, motor_time_constant, tilt_limits_deg, tilt_rate_limit_deg_s,
//            servo_time_constant, rotor_inertia
//   sim:     model (rigid_body | paper), ground (true | false)
//   initial: rotor_speeds, tilt_deg
#pragma once

#include "config/section_reader.hpp"
#include "config/yaml_reader.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/actuator_params.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

void read_actuator_keys(config::SectionReader& vehicle, ActuatorParams& params);
void read_sim_model_keys(config::SectionReader& sim, SimSettings& settings);
void read_initial_actuator_keys(config::SectionReader& initial, ActuatorValues& actuators);

// Four tilts in degrees (checked by the key table) in radians.
RotorVector tilts_to_radians(const RotorVector& deg);

// With sim.ground on, the initial position must not be below the ground (z >= 0).
void check_initial_above_ground(const YamlValue& initial, const Scenario& scenario);

}  // namespace tiltsim
