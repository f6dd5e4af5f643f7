// The value checks of the configuration readers, each written once: read a YamlValue, fail at it
// with a located message ("FILE:LINE:COL: key.path: must be > 0 (got -1)") or return the value.
#pragma once

#include <Eigen/Core>

#include "config/yaml_reader.hpp"
#include "tiltsim/core/state.hpp"

namespace tiltsim {

double positive(const YamlValue& v);                // > 0
double non_negative(const YamlValue& v);            // >= 0
Eigen::Vector3d positive3(const YamlValue& v);      // three numbers, each > 0
Eigen::Vector3d non_negative3(const YamlValue& v);  // three numbers, each >= 0

// Four rotor speeds [rad/s], each >= 0.
RotorVector rotor_speeds(const YamlValue& v);

// Four tilts given in degrees, each in (-90, 90) (at +-90 deg the thrust is horizontal); returned
// in radians.
RotorVector tilts_from_degrees(const YamlValue& v);

}  // namespace tiltsim
