#include "tiltsim/control/operating_point.hpp"

#include <cmath>

#include "tiltsim/model/allocation.hpp"

namespace tiltsim {

ActuatorValues theorem_hover(const Vehicle& vehicle, const EulerAngles& attitude) {
  ActuatorValues hover;
  // Theorem 1: phi = theta_1 / 2; Theorem 2: theta = theta_2 / 2; pairs parallel (Eq. (21) as
  // corrected, erratum E5).
  hover.tilts = pair_tilts(2.0 * attitude.roll, 2.0 * attitude.pitch);
  // Eq. (14), written for any roll and pitch (docs/model.md Eq. (M12)).
  const Eigen::Vector3d up_B = world_up_B(attitude);  // R_WB^T e_z
  Eigen::Vector3d mean_axis_B = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumRotors; ++i) mean_axis_B += 0.25 * thrust_axis_B(i, hover.tilts[i]);
  const double c = up_B.dot(mean_axis_B);
  const double w_h =
      std::sqrt(vehicle.mass * vehicle.gravity / (4.0 * vehicle.thrust_coefficient * c));
  hover.rotor_speeds.setConstant(w_h);
  return hover;
}

}  // namespace tiltsim
