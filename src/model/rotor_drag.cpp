#include "tiltsim/model/rotor_drag.hpp"

namespace tiltsim {

Wrench rotor_drag_wrench_B(const Vehicle& vehicle, const ActuatorValues& actual,
                           const Eigen::Vector3d& v_air_B, const Eigen::Vector3d& w_WB_B) {
  return rotor_drag_wrench_B(vehicle, actual, thrust_axes_B(actual.tilts), v_air_B, w_WB_B);
}

Wrench rotor_drag_wrench_B(const Vehicle& vehicle, const ActuatorValues& actual,
                           const RotorAxes& axes, const Eigen::Vector3d& v_air_B,
                           const Eigen::Vector3d& w_WB_B) {
  // The hubs lie in the body's x-y plane, r_i = (rx, ry, 0) (allocation.hpp, Eq. (M5)), so the
  // cross products are written out for z = 0: the same values as Eigen's general ones for these
  // hubs, without their products by zero (this runs at every stage of a step with rotor drag).
  const double l = vehicle.arm_length;
  const double hub[kNumRotors][2] = {{l, 0.0}, {0.0, l}, {-l, 0.0}, {0.0, -l}};  // rx, ry [m]
  const double wx = w_WB_B.x(), wy = w_WB_B.y(), wz = w_WB_B.z();
  Wrench w;
  for (int i = 0; i < kNumRotors; ++i) {
    const double rx = hub[i][0], ry = hub[i][1];
    const Eigen::Vector3d& a = axes[static_cast<std::size_t>(i)];
    // Eq. (W12): v_i = v_air_B + w x r_i, with r_i = (rx, ry, 0).
    const Eigen::Vector3d v_hub(v_air_B.x() - wz * ry, v_air_B.y() + wz * rx,
                                v_air_B.z() + (wx * ry - wy * rx));
    const Eigen::Vector3d v_in_plane = v_hub - a.dot(v_hub) * a;
    const Eigen::Vector3d h =
        -vehicle.rotor_drag_coefficient * actual.rotor_speeds[i] * v_in_plane;  // Eq. (W13)
    w.f_B += h;
    w.tau_B += Eigen::Vector3d(ry * h.z(), -rx * h.z(), rx * h.y() - ry * h.x());  // r_i x H_i
  }
  return w;
}

}  // namespace tiltsim
