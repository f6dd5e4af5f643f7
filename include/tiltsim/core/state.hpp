// The simulated state, its time derivative, and the actuator values that drive it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tiltsim {

// The vehicle has four rotors; rotor i (1-based, as in the paper) is element i-1 of a RotorVector.
constexpr int kNumRotors = 4;
using RotorVector = Eigen::Matrix<double, kNumRotors, 1>;  // one value per rotor

// Rotor speeds and tilts, element i-1 for rotor i. Used both for commands (controller output,
// open-loop schedule) and for the values applied to the dynamics.
struct ActuatorValues {
  RotorVector rotor_speeds = RotorVector::Zero();  // [rad/s] w_1..w_4
  RotorVector tilts = RotorVector::Zero();         // [rad] theta_1..theta_4 (see allocation.hpp)
};

// Rigid-body state. Attitude is carried as a unit quaternion; Euler angles appear only at the
// edges (input, output, controller).
struct State {
  Eigen::Vector3d p_WB{0, 0, 0};  // [m] position of B's origin in W
  Eigen::Vector3d v_WB{0, 0, 0};  // [m/s] velocity of B in W, expressed in W
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};  // attitude R_WB as a unit quaternion
  Eigen::Vector3d w_WB_B{0, 0, 0};  // [rad/s] body rates (p, q, r), expressed in B
  // Actual rotor speeds and tilts (actuators.hpp). With a motor or servo lag they are integrated
  // with the body; an ideal channel holds the (clamped) command over each step.
  ActuatorValues actuators;
};

// Time derivative of State. q_dot holds the quaternion derivative's coefficients in Eigen's
// (x, y, z, w) order.
struct StateDot {
  Eigen::Vector3d p_dot{0, 0, 0};                // [m/s]
  Eigen::Vector3d v_dot{0, 0, 0};                // [m/s^2]
  Eigen::Vector4d q_dot{0, 0, 0, 0};             // [1/s]
  Eigen::Vector3d w_dot{0, 0, 0};                // [rad/s^2]
  Eigen::Vector4d rotor_speeds_dot{0, 0, 0, 0};  // [rad/s^2] actual rotor accelerations
  Eigen::Vector4d tilts_dot{0, 0, 0, 0};         // [rad/s] actual tilt rates
};

}  // namespace tiltsim
