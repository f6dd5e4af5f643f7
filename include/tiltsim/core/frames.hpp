// Frames, attitude parametrisation and angle helpers: the one convention tiltsim uses.
//
// World frame W: inertial, z up; gravity is (0, 0, -g) in W.
// Body frame B: origin at the centre of mass; x through rotor 1, y through rotor 2, z up along the
// untilted thrust. Rotors 3 and 4 sit on -x and -y.
// Attitude: roll phi, pitch theta, yaw psi with R_WB = Rz(psi) Ry(theta) Rx(phi), the paper's Eq.
// (1) (x-y-z rotation sequence applied to the body, i.e. Z-Y-X Tait-Bryan angles). R_WB maps
// coordinates in B to coordinates in W: v_W = R_WB v_B. q_WB is the same rotation as a unit
// quaternion (Hamilton convention, as Eigen::Quaterniond).
//
// Names follow the monogram style: p_WB is the position of B in W, v_WB its velocity in W,
// w_WB_B the angular velocity of B in W expressed in B (p, q, r), f_B and tau_B a force and torque
// expressed in B. All quantities are SI (m, s, kg, rad) unless a name ends in _deg.
// See docs/model.md, section "Convention".
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tiltsim {

constexpr double kPi = 3.14159265358979323846;

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

// The domain of a roll or pitch angle given as input (a hover attitude, a trim, an attitude
// correction): |angle| < 90 deg, where z_B still points up and the Z-Y-X angles are regular.
constexpr double kAttitudeDomainDeg = 90.0;  // [deg]

// Z-Y-X Euler angles of R_WB = Rz(yaw) Ry(pitch) Rx(roll).
struct EulerAngles {
  double roll = 0.0;   // [rad] phi
  double pitch = 0.0;  // [rad] theta
  double yaw = 0.0;    // [rad] psi
};

// Eq. (1) of the paper.
Eigen::Matrix3d rotation_from_euler(const EulerAngles& e);
Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e);

// The world's up direction in B, R_WB^T e_z: row 2 of Eq. (1), equal to
// rotation_from_euler(e).row(2) to the last bit, without computing the yaw terms.
Eigen::Vector3d world_up_B(const EulerAngles& e);

// Inverse of Eq. (1): roll and yaw in (-pi, pi], pitch in [-pi/2, pi/2].
EulerAngles euler_from_rotation(const Eigen::Matrix3d& R_WB);
EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q_WB);

// Body rates from Euler-angle rates: w_WB_B = E(roll, pitch) * (roll_dot, pitch_dot, yaw_dot).
// docs/model.md, Eq. (M4).
Eigen::Matrix3d euler_rates_to_body_rates(const EulerAngles& e);

// Wraps an angle into (-pi, pi].
double wrap_angle(double angle);

}  // namespace tiltsim
