#include "tiltsim/core/frames.hpp"

#include <algorithm>
#include <cmath>

namespace tiltsim {

Eigen::Matrix3d rotation_from_euler(const EulerAngles& e) {
  // Eq. (1): R_WB = Rz(psi) Ry(theta) Rx(phi).
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
  const double cp = std::cos(e.yaw), sp = std::sin(e.yaw);
  Eigen::Matrix3d R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return R;
}

Eigen::Vector3d world_up_B(const EulerAngles& e) {
  // The products of rotation_from_euler's last row.
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
  return {-st, ct * sf, ct * cf};
}

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(e.yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(e.pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(e.roll, Eigen::Vector3d::UnitX());
  return q.normalized();
}

EulerAngles euler_from_rotation(const Eigen::Matrix3d& R) {
  EulerAngles e;
  e.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  e.roll = wrap_angle(std::atan2(R(2, 1), R(2, 2)));
  e.yaw = wrap_angle(std::atan2(R(1, 0), R(0, 0)));
  return e;
}

EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q) {
  return euler_from_rotation(q.toRotationMatrix());
}

Eigen::Matrix3d euler_rates_to_body_rates(const EulerAngles& e) {
  // docs/model.md Eq. (M4): w_WB_B = Rx^T (e_x phi_dot + Ry^T (e_y theta_dot + e_z psi_dot)).
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
  Eigen::Matrix3d E;
  E << 1.0, 0.0, -st,    //
      0.0, cf, sf * ct,  //
      0.0, -sf, cf * ct;
  return E;
}

double wrap_angle(double angle) {
  // Already in (-pi, pi]: remainder() would return it unchanged (exactly), so skip the call; most
  // angles wrapped per step (atan2 results, attitude errors) are in range.
  if (angle > -kPi && angle <= kPi) return angle;
  double a = std::remainder(angle, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace tiltsim
