#include "tiltsim/model/rotor_gyro.hpp"

#include <cassert>
#include <cmath>

#include "tiltsim/core/unreachable.hpp"
#include "tiltsim/model/allocation.hpp"

namespace tiltsim {
namespace {
// Sense of rotor i's spin along a_i: opposite to its reaction torque's sign sigma_i.
double spin_sense(int index) { return -kSpinDirection[static_cast<std::size_t>(index)]; }
}  // namespace

Eigen::Vector3d thrust_axis_tilt_derivative_B(int index, double tilt) {
  assert(index >= 0 && index < kNumRotors);
  // d/dtheta of a1 = (0, s, c), a2 = (-s, 0, c), a3 = (0, -s, c), a4 = (s, 0, c).
  const double s = std::sin(tilt), c = std::cos(tilt);
  switch (index) {
    case 0:
      return {0.0, c, -s};
    case 1:
      return {-c, 0.0, -s};
    case 2:
      return {0.0, -c, -s};
    case 3:
      return {c, 0.0, -s};
  }
  unreachable();  // index is 0..3 (asserted above)
}

Eigen::Vector3d rotor_angular_momentum_B(double rotor_inertia, const ActuatorValues& actual) {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumRotors; ++i) {
    // Eq. (F14).
    h += spin_sense(i) * rotor_inertia * actual.rotor_speeds[i] * thrust_axis_B(i, actual.tilts[i]);
  }
  return h;
}

Eigen::Vector3d rotor_gyroscopic_torque_B(double rotor_inertia, const ActuatorValues& actual,
                                          const ActuatorRates& rates,
                                          const Eigen::Vector3d& w_WB_B) {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Vector3d h_dot = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumRotors; ++i) {
    const double jr = spin_sense(i) * rotor_inertia;
    const Eigen::Vector3d a = thrust_axis_B(i, actual.tilts[i]);
    h += jr * actual.rotor_speeds[i] * a;  // Eq. (F14)
    // Eq. (F15): spin acceleration along a_i, and a_i turning with the tilt.
    h_dot += jr * (rates.rotor_accelerations[i] * a +
                   actual.rotor_speeds[i] * rates.tilt_rates[i] *
                       thrust_axis_tilt_derivative_B(i, actual.tilts[i]));
  }
  return -(h_dot + w_WB_B.cross(h));  // Eq. (F16)
}

}  // namespace tiltsim
