// Physical parameters of the tilting-rotor quadcopter. Loaded from a vehicle YAML file
// (configs/vehicle.yaml); every field carries its unit and its symbol in the paper.
#pragma once

#include <Eigen/Core>

#include "tiltsim/model/actuator_params.hpp"

namespace tiltsim {

struct Vehicle {
  double mass = 0.0;                      // [kg] m
  double gravity = 0.0;                   // [m/s^2] g
  double arm_length = 0.0;                // [m] l, centre of mass to each rotor hub
  Eigen::Vector3d inertia{0, 0, 0};       // [kg m^2] Ix, Iy, Iz (principal axes = body axes)
  double thrust_coefficient = 0.0;        // [N/(rad/s)^2] Kf, F_i = Kf w_i^2 (Eq. (3))
  double torque_coefficient = 0.0;        // [N m/(rad/s)^2] Km, M_i = Km w_i^2 (Eq. (5))
  Eigen::Vector3d linear_drag{0, 0, 0};   // [N/(m/s)] C1, C2, C3, world frame (Eq. (2))
  Eigen::Vector3d angular_drag{0, 0, 0};  // [N m/(rad/s)] C1', C2', C3', body frame (Eq. (4))
  double rotor_drag_coefficient = 0.0;  // [N/((m/s)(rad/s))] k_h, H-force (rotor_drag.hpp); 0: off
  ActuatorParams
      actuators;  // limits, lags and rotor inertia; the defaults are the paper's ideal actuators
};

}  // namespace tiltsim
