// Strict reading of the model-fidelity keys, called by loader.cpp's section readers on their
// MapReader (same located errors, "FILE:LINE:COL: key.path: what is wrong").
//   vehicle: rotor_speed_limits, motor_time_constant, tilt_limits_deg, tilt_rate_limit_deg_s,
//            servo_time_constant, rotor_inertia
//   sim:     model (rigid_body | paper), ground (true | false)
//   initial: rotor_speeds, tilt_deg
#pragma once

#include "config/yaml_reader.hpp"
#include "tiltsim/core/state.hpp"
#include "tiltsim/model/actuator_params.hpp"
#include "tiltsim/sim/scenario.hpp"

namespace tiltsim {

void read_actuator_keys(MapReader& vehicle, ActuatorParams& params);
void read_sim_model_keys(MapReader& sim, SimSettings& settings);
void read_initial_actuator_keys(MapReader& initial, ActuatorValues& actuators);

// With sim.ground on, the initial position must not be below the ground (z >= 0).
void check_initial_above_ground(const YamlValue& initial, const Scenario& scenario);

}  // namespace tiltsim
