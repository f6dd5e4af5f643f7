#include "tiltsim/model/rotor_drag.hpp"

namespace tiltsim {

RotorAxes thrust_axes_B(const RotorVector& tilts) {
  RotorAxes axes;
  for (int i = 0; i < kNumRotors; ++i) {
    axes[static_cast<std::size_t>(i)] = thrust_axis_B(i, tilts[i]);
  }
  return axes;
}

Wrench rotor_drag_wrench_B(const Vehicle& vehicle, const ActuatorValues& actual,
                           const Eigen::Vector3d& v_air_B, const Eigen::Vector3d& w_WB_B) {
  return rotor_drag_wrench_B(vehicle, actual, thrust_axes_B(actual.tilts), v_air_B, w_WB_B);
}

Wrench rotor_drag_wrench_B(const Vehicle& vehicle, const ActuatorValues& actual,
                           const RotorAxes& axes, const Eigen::Vector3d& v_air_B,
                           const Eigen::Vector3d& w_WB_B) {
  Wrench w;
  for (int i = 0; i < kNumRotors; ++i) {
    const Eigen::Vector3d r = rotor_position_B(vehicle.arm_length, i);
    const Eigen::Vector3d& a = axes[static_cast<std::size_t>(i)];
    const Eigen::Vector3d v_hub = v_air_B + w_WB_B.cross(r);  // Eq. (W12)
    const Eigen::Vector3d v_in_plane = v_hub - a.dot(v_hub) * a;
    const Eigen::Vector3d h =
        -vehicle.rotor_drag_coefficient * actual.rotor_speeds[i] * v_in_plane;  // Eq. (W13)
    w.f_B += h;
    w.tau_B += r.cross(h);
  }
  return w;
}

}  // namespace tiltsim
