#include "tiltsim/model/allocation.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {

Eigen::Vector3d rotor_position_B(double arm_length, int index) {
  assert(index >= 0 && index < kNumRotors);
  // r1 = (l,0,0), r2 = (0,l,0), r3 = (-l,0,0), r4 = (0,-l,0): docs/model.md Eq. (M5).
  // Plain constants (no function-local static to guard); each element is arm_length times the
  // direction's, as Eigen's scalar * vector computes it.
  static constexpr double kHubDirections[kNumRotors][3] = {
      {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, -1.0, 0.0}};
  const double* d = kHubDirections[index];
  return {arm_length * d[0], arm_length * d[1], arm_length * d[2]};
}

Eigen::Vector3d thrust_axis_B(int index, double tilt) {
  assert(index >= 0 && index < kNumRotors);
  // Right-handed rotation of e_z by `tilt` about the unit vector from hub to centre, -r_i / l:
  // a = cos(tilt) e_z + sin(tilt) (-r_i / l) x e_z. docs/model.md Eq. (M6).
  const double s = std::sin(tilt), c = std::cos(tilt);
  switch (index) {
    case 0:
      return {0.0, s, c};  // about -x
    case 1:
      return {-s, 0.0, c};  // about -y
    case 2:
      return {0.0, -s, c};  // about +x
    case 3:
      return {s, 0.0, c};  // about +y
  }
  unreachable();  // index is 0..3 (asserted above)
}

Wrench rotor_wrench_B(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                      const RotorVector& tilts) {
  // docs/model.md Eq. (M7).
  // The four axes first: their sin/cos calls are independent, so the CPU overlaps them (the
  // same operations, and the sums below in the same order).
  Eigen::Vector3d axes[kNumRotors];
  for (int i = 0; i < kNumRotors; ++i) axes[i] = thrust_axis_B(i, tilts[i]);
  Wrench w;
  for (int i = 0; i < kNumRotors; ++i) {
    const double w2 = rotor_speeds[i] * rotor_speeds[i];
    const Eigen::Vector3d& a = axes[static_cast<std::size_t>(i)];
    const Eigen::Vector3d thrust = vehicle.thrust_coefficient * w2 * a;
    w.f_B += thrust;
    w.tau_B += rotor_position_B(vehicle.arm_length, i).cross(thrust) +
               kSpinDirection[static_cast<std::size_t>(i)] * vehicle.torque_coefficient * w2 * a;
  }
  return w;
}

Wrench rotor_wrench_B(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                      const RotorVector& tilts, const RotorVector& effectiveness) {
  // docs/model.md Eq. (M7) with each rotor's share scaled by e_i: docs/faults.md Eq. (X1).
  return rotor_wrench_B(vehicle, rotor_speeds, thrust_axes_B(tilts), effectiveness);
}

RotorAxes thrust_axes_B(const RotorVector& tilts) {
  RotorAxes axes;
  for (int i = 0; i < kNumRotors; ++i)
    axes[static_cast<std::size_t>(i)] = thrust_axis_B(i, tilts[i]);
  return axes;
}

Wrench rotor_wrench_B(const Vehicle& vehicle, const RotorVector& rotor_speeds,
                      const RotorAxes& axes, const RotorVector& effectiveness) {
  // docs/model.md Eq. (M7) with each rotor's share scaled by e_i (docs/faults.md Eq. (X1)), from
  // the axes a_i given.
  Wrench w;
  for (int i = 0; i < kNumRotors; ++i) {
    const double w2 = effectiveness[i] * (rotor_speeds[i] * rotor_speeds[i]);
    const Eigen::Vector3d& a = axes[static_cast<std::size_t>(i)];
    const Eigen::Vector3d thrust = vehicle.thrust_coefficient * w2 * a;
    w.f_B += thrust;
    w.tau_B += rotor_position_B(vehicle.arm_length, i).cross(thrust) +
               kSpinDirection[static_cast<std::size_t>(i)] * vehicle.torque_coefficient * w2 * a;
  }
  return w;
}

const Eigen::Matrix4d& mixing_matrix() {
  // Eq. (19), as printed; columns: (w_h + dw_f, dw_phi, dw_theta, dw_psi).
  static const Eigen::Matrix4d kMixing = (Eigen::Matrix4d() << 1, 0, -1, 1,  //
                                          1, 1, 0, -1,                       //
                                          1, 0, 1, 1,                        //
                                          1, -1, 0, -1)
                                             .finished();
  return kMixing;
}

RotorVector pair_tilts(double tilt_1, double tilt_2) { return {tilt_1, tilt_2, -tilt_1, -tilt_2}; }

}  // namespace tiltsim
