#include "config/checks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tiltsim/core/frames.hpp"

namespace tiltsim {

double positive(const YamlValue& v) {
  const double x = v.as_double();
  if (!(x > 0.0)) v.fail(fmt::format("must be > 0 (got {})", x));
  return x;
}

double non_negative(const YamlValue& v) {
  const double x = v.as_double();
  if (!(x >= 0.0)) v.fail(fmt::format("must be >= 0 (got {})", x));
  return x;
}

Eigen::Vector3d positive3(const YamlValue& v) {
  const Eigen::Vector3d x = v.as_vector3();
  for (int i = 0; i < 3; ++i) {
    if (!(x[i] > 0.0)) v.fail(fmt::format("element {} must be > 0 (got {})", i, x[i]));
  }
  return x;
}

Eigen::Vector3d non_negative3(const YamlValue& v) {
  const Eigen::Vector3d x = v.as_vector3();
  for (int i = 0; i < 3; ++i) {
    if (!(x[i] >= 0.0)) v.fail(fmt::format("element {} must be >= 0 (got {})", i, x[i]));
  }
  return x;
}

Eigen::Vector4d rotor_speeds(const YamlValue& v) {
  const Eigen::Vector4d w = v.as_vector4();
  for (int i = 0; i < 4; ++i) {
    if (w[i] < 0.0) v.fail(fmt::format("element {} must be >= 0 (got {})", i, w[i]));
  }
  return w;
}

Eigen::Vector4d tilts_from_degrees(const YamlValue& v) {
  const Eigen::Vector4d deg = v.as_vector4();
  Eigen::Vector4d rad;
  for (int i = 0; i < 4; ++i) {
    if (!(std::abs(deg[i]) < 90.0)) {
      v.fail(fmt::format("element {} must lie in (-90, 90) degrees (got {})", i, deg[i]));
    }
    rad[i] = deg_to_rad(deg[i]);
  }
  return rad;
}

}  // namespace tiltsim
