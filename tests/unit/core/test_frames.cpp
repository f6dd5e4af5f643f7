// Frames and attitude: Eq. (1), its inverse, the quaternion form, angle wrapping and the map from
// Euler-angle rates to body rates.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/core/frames.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::kEps;
using tiltsim::test::max_abs_diff;
using tiltsim::test::str;

namespace {

// Attitudes spread over all three ranges, with pitch kept away from the +-90 deg singularity.
std::vector<EulerAngles> sample_attitudes() {
  std::vector<EulerAngles> out;
  for (double roll : {-170.0, -45.0, 0.0, 10.0, 120.0}) {
    for (double pitch : {-80.0, -18.0, 0.0, 30.0, 75.0}) {
      for (double yaw : {-179.0, -90.0, 0.0, 33.0, 180.0}) {
        out.push_back(euler_deg(roll, pitch, yaw));
      }
    }
  }
  return out;
}

// Elementary rotations, written out independently of the code under test.
Eigen::Matrix3d rot_x(double a) {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}
Eigen::Matrix3d rot_y(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Eigen::Matrix3d rot_z(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

// vee of a skew-symmetric matrix: S = [w]x -> w.
Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

// Entries of a rotation are products of at most three sines/cosines (each within 1 ulp, |.| <= 1)
// and one sum, so two ways of computing them agree to a few ulp: 8 eps is a safe bound.
constexpr double kMatrixTol = 8 * kEps;

}  // namespace

TEST_CASE("rotation_from_euler has the entries of Eq. (1)", "[frames]") {
  for (const EulerAngles& e : sample_attitudes()) {
    const double cf = std::cos(e.roll), sf = std::sin(e.roll);
    const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
    const double cp = std::cos(e.yaw), sp = std::sin(e.yaw);
    Eigen::Matrix3d eq1;  // Eq. (1) of the paper, as printed
    eq1 << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
        sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,     //
        -st, ct * sf, ct * cf;
    const Eigen::Matrix3d R = rotation_from_euler(e);
    INFO("roll " << e.roll << " pitch " << e.pitch << " yaw " << e.yaw);
    CHECK(max_abs_diff(R, eq1) <= kMatrixTol);
    // ... which is the x-y-z sequence of Eq. (1)'s text: Rz(psi) Ry(theta) Rx(phi).
    CHECK(max_abs_diff(R, rot_z(e.yaw) * rot_y(e.pitch) * rot_x(e.roll)) <= kMatrixTol);
    CHECK(max_abs_diff(R * R.transpose(), Eigen::Matrix3d::Identity()) <= kMatrixTol);
    CHECK(std::abs(R.determinant() - 1.0) <= kMatrixTol);
  }
}

TEST_CASE("rotation_from_euler maps body axes to the expected world axes", "[frames]") {
  // Roll +90 deg turns body y onto world z (right-handed about x); pitch +90 deg turns body z onto
  // world x; yaw +90 deg turns body x onto world y. cos(pi/2) rounds to 6.1e-17, hence 8 eps.
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(),
                        ez = Eigen::Vector3d::UnitZ();
  CHECK(max_abs_diff(rotation_from_euler(euler_deg(90, 0, 0)) * ey, ez) <= kMatrixTol);
  CHECK(max_abs_diff(rotation_from_euler(euler_deg(0, 90, 0)) * ez, ex) <= kMatrixTol);
  CHECK(max_abs_diff(rotation_from_euler(euler_deg(0, 0, 90)) * ex, ey) <= kMatrixTol);
  CHECK(rotation_from_euler({}) == Eigen::Matrix3d::Identity());
}

TEST_CASE("quaternion_from_euler is the same rotation as Eq. (1)", "[frames]") {
  for (const EulerAngles& e : sample_attitudes()) {
    const Eigen::Quaterniond q = quaternion_from_euler(e);
    INFO("roll " << e.roll << " pitch " << e.pitch << " yaw " << e.yaw);
    // A unit quaternion to rounding (normalised once: |q| - 1 within a couple of eps).
    CHECK(std::abs(q.norm() - 1.0) <= 4 * kEps);
    // The quaternion-to-matrix map is quadratic in the coefficients: a few more ulp than Eq. (1).
    CHECK(max_abs_diff(q.toRotationMatrix(), rotation_from_euler(e)) <= 2 * kMatrixTol);
  }
}

TEST_CASE("euler_from_rotation inverts Eq. (1) for angles in range", "[frames]") {
  for (const EulerAngles& e : sample_attitudes()) {
    INFO("roll " << e.roll << " pitch " << e.pitch << " yaw " << e.yaw);
    // asin amplifies an entry's rounding by 1/cos(pitch) <= 1/cos(80 deg) = 5.8, atan2 by at most
    // 1/cos(pitch) too: a few ulp of pi times 6, so 1e-14 rad is a safe bound.
    const double tol = 1e-14;
    const EulerAngles back = euler_from_rotation(rotation_from_euler(e));
    CHECK(std::abs(back.pitch - e.pitch) <= tol);
    CHECK(std::abs(wrap_angle(back.roll - e.roll)) <= tol);
    CHECK(std::abs(wrap_angle(back.yaw - e.yaw)) <= tol);
    const EulerAngles via_q = euler_from_quaternion(quaternion_from_euler(e));
    CHECK(std::abs(via_q.pitch - e.pitch) <= tol);
    CHECK(std::abs(wrap_angle(via_q.roll - e.roll)) <= tol);
    CHECK(std::abs(wrap_angle(via_q.yaw - e.yaw)) <= tol);
  }
}

TEST_CASE("euler_from_rotation returns angles in the documented ranges", "[frames]") {
  // Pitch beyond 90 deg is the same rotation as (roll + 180, 180 - pitch, yaw + 180): the inverse
  // must pick the representative with pitch in [-90, 90] and roll, yaw in (-180, 180].
  for (const EulerAngles& e :
       {euler_deg(0, 100, 0), euler_deg(200, -120, 270), euler_deg(-190, 0, 540)}) {
    const Eigen::Matrix3d R = rotation_from_euler(e);
    const EulerAngles back = euler_from_rotation(R);
    INFO("roll " << e.roll << " pitch " << e.pitch << " yaw " << e.yaw);
    CHECK(back.pitch >= -kPi / 2);
    CHECK(back.pitch <= kPi / 2);
    CHECK(back.roll > -kPi);
    CHECK(back.roll <= kPi);
    CHECK(back.yaw > -kPi);
    CHECK(back.yaw <= kPi);
    CHECK(max_abs_diff(rotation_from_euler(back), R) <= 4 * kMatrixTol);
  }
  // The pitch = 100 deg case explicitly: (180, 80, 180).
  const EulerAngles e = euler_from_rotation(rotation_from_euler(euler_deg(0, 100, 0)));
  CHECK(std::abs(e.pitch - deg_to_rad(80)) <= 1e-14);
  CHECK(std::abs(std::abs(e.roll) - kPi) <= 1e-14);
  CHECK(std::abs(std::abs(e.yaw) - kPi) <= 1e-14);
}

TEST_CASE("wrap_angle maps into -pi excluded to pi included", "[frames]") {
  // Exact cases: the boundary belongs to +pi.
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(1.0) == 1.0);
  CHECK(wrap_angle(-1.0) == -1.0);
  CHECK(wrap_angle(2.0 * kPi) == 0.0);
  // remainder() is exact, but 2 pi k + x is rounded when formed: error a few ulp of the input.
  CHECK(wrap_angle(1.5 * kPi) == Approx(-0.5 * kPi).margin(4 * kEps * 1.5 * kPi));
  CHECK(wrap_angle(-1.5 * kPi) == Approx(0.5 * kPi).margin(4 * kEps * 1.5 * kPi));
  CHECK(wrap_angle(2.0 * kPi + 0.1) == Approx(0.1).margin(4 * kEps * 2.0 * kPi));
  for (double a : {3.0 * kPi, -3.0 * kPi, 100.0, -100.0, 1e6, -7.0 * kPi + 1e-3}) {
    const double w = wrap_angle(a);
    INFO("angle " << a << " wrapped " << w);
    CHECK(w > -kPi);
    CHECK(w <= kPi);
    // Same angle: differs from the input by a whole number of turns (to the input's rounding).
    const double turns = (a - w) / (2.0 * kPi);
    CHECK(std::abs(turns - std::round(turns)) <= 1e-9);
  }
}

TEST_CASE("degree conversions are exact at 180 deg and invert each other", "[frames]") {
  CHECK(deg_to_rad(180.0) == kPi);
  CHECK(rad_to_deg(kPi) == 180.0);
  CHECK(rad_to_deg(deg_to_rad(18.0)) == Approx(18.0).epsilon(2 * kEps));
}

TEST_CASE("euler_rates_to_body_rates matches a finite difference of R_WB", "[frames]") {
  // w_B = vee(R^T R_dot) for the rotation R(t) = Eq. (1)(e0 + rates t), with R_dot from a central
  // difference of step h. Truncation error h^2 |R'''| / 6 ~ 1e-10 * 3^3 / 6 = 5e-10 for rates of
  // order 1-3 rad/s; rounding eps / h ~ 2e-11. 2e-9 bounds both.
  const double h = 1e-5;
  const double tol = 2e-9;
  for (const EulerAngles& e0 : sample_attitudes()) {
    const Eigen::Vector3d rates(0.7, -1.3, 2.1);  // roll_dot, pitch_dot, yaw_dot [rad/s]
    auto R_at = [&](double t) {
      return rotation_from_euler(
          {e0.roll + rates.x() * t, e0.pitch + rates.y() * t, e0.yaw + rates.z() * t});
    };
    const Eigen::Matrix3d R_dot = (R_at(h) - R_at(-h)) / (2.0 * h);
    const Eigen::Matrix3d S = R_at(0).transpose() * R_dot;
    INFO("roll " << e0.roll << " pitch " << e0.pitch << " yaw " << e0.yaw);
    CHECK(max_abs_diff(S, -S.transpose()) <= 2 * tol);  // skew-symmetric
    const Eigen::Vector3d w_fd = vee(S);
    const Eigen::Vector3d w = euler_rates_to_body_rates(e0) * rates;
    INFO("finite difference " << str(w_fd) << " mapped " << str(w));
    CHECK(max_abs_diff(w, w_fd) <= tol);
  }
}

TEST_CASE("euler_rates_to_body_rates at level attitude is the identity", "[frames]") {
  // At roll = pitch = 0 the Euler-angle rates are the body rates, whatever the yaw.
  CHECK(euler_rates_to_body_rates(euler_deg(0, 0, 73)) == Eigen::Matrix3d::Identity());
}
