#include "config/checks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"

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

RotorVector rotor_speeds(const YamlValue& v) {
  const RotorVector w = v.as_vector4();
  for (int i = 0; i < kNumRotors; ++i) {
    if (w[i] < 0.0) v.fail(fmt::format("element {} must be >= 0 (got {})", i, w[i]));
  }
  return w;
}

RotorVector tilts_from_degrees(const YamlValue& v) {
  const RotorVector deg = v.as_vector4();
  RotorVector rad;
  for (int i = 0; i < kNumRotors; ++i) {
    if (!(std::abs(deg[i]) < kTiltDomainDeg)) {
      v.fail(fmt::format("element {0} must lie in (-{2}, {2}) degrees (got {1})", i, deg[i],
                         kTiltDomainDeg));
    }
    rad[i] = deg_to_rad(deg[i]);
  }
  return rad;
}

}  // namespace tiltsim
