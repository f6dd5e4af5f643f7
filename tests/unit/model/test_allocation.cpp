// Allocation geometry: hub positions, thrust axes for known tilts, the rotor wrench, the mixing of
// Eq. (19) and the parallel pair tilts. Exact values where the geometry allows.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "tiltsim/model/allocation.hpp"

using namespace tiltsim;
using tiltsim::test::kEps;
using tiltsim::test::level_hover_speed;
using tiltsim::test::max_abs_diff;
using tiltsim::test::reference_vehicle;
using tiltsim::test::str;

namespace {

// deg_to_rad rounds the angle (<= 0.5 ulp) and sin/cos add <= 1 ulp each: a thrust-axis component
// computed from a tilt in degrees is within 4 eps of its exact value.
constexpr double kAxisTol = 4 * kEps;

// A wrench's scale for the tolerance of a sum of four rotor terms: l Kf w^2 and Kf w^2 summed four
// times, each term within a few ulp.
double wrench_tol(const Vehicle& v, double w) {
  return 16 * kEps * (1.0 + v.arm_length) * v.thrust_coefficient * w * w;
}

Eigen::Vector4d speeds_from_mixing(double w_h, double dw_f, double dw_phi, double dw_theta,
                                   double dw_psi) {
  return mixing_matrix() * Eigen::Vector4d(w_h + dw_f, dw_phi, dw_theta, dw_psi);
}

}  // namespace

TEST_CASE("rotor hubs sit at (l,0,0), (0,l,0), (-l,0,0), (0,-l,0)", "[allocation]") {
  const double l = 0.225;
  CHECK(rotor_position_B(l, 0) == Eigen::Vector3d(l, 0, 0));
  CHECK(rotor_position_B(l, 1) == Eigen::Vector3d(0, l, 0));
  CHECK(rotor_position_B(l, 2) == Eigen::Vector3d(-l, 0, 0));
  CHECK(rotor_position_B(l, 3) == Eigen::Vector3d(0, -l, 0));
}

TEST_CASE("thrust axes are e_z at zero tilt", "[allocation]") {
  for (int i = 0; i < kNumRotors; ++i) CHECK(thrust_axis_B(i, 0.0) == Eigen::Vector3d::UnitZ());
}

TEST_CASE("thrust axes at 30 deg tilt are (0,1/2,c), (-1/2,0,c), (0,-1/2,c), (1/2,0,c)",
          "[allocation]") {
  const double t = deg_to_rad(30.0);
  const double c = std::sqrt(3.0) / 2.0;
  CHECK(max_abs_diff(thrust_axis_B(0, t), Eigen::Vector3d(0, 0.5, c)) <= kAxisTol);
  CHECK(max_abs_diff(thrust_axis_B(1, t), Eigen::Vector3d(-0.5, 0, c)) <= kAxisTol);
  CHECK(max_abs_diff(thrust_axis_B(2, t), Eigen::Vector3d(0, -0.5, c)) <= kAxisTol);
  CHECK(max_abs_diff(thrust_axis_B(3, t), Eigen::Vector3d(0.5, 0, c)) <= kAxisTol);
  // 90 deg lays each axis flat, pointing the way the right-handed turn about hub->centre takes e_z.
  const double q = deg_to_rad(90.0);
  CHECK(max_abs_diff(thrust_axis_B(0, q), Eigen::Vector3d(0, 1, 0)) <= kAxisTol);
  CHECK(max_abs_diff(thrust_axis_B(1, q), Eigen::Vector3d(-1, 0, 0)) <= kAxisTol);
  CHECK(max_abs_diff(thrust_axis_B(2, q), Eigen::Vector3d(0, -1, 0)) <= kAxisTol);
  CHECK(max_abs_diff(thrust_axis_B(3, q), Eigen::Vector3d(1, 0, 0)) <= kAxisTol);
}

TEST_CASE("a tilt turns the thrust axis right-handed about the hub-to-centre unit vector",
          "[allocation]") {
  // Independent construction: rotate e_z by the tilt about -r_i / l with Eigen's AngleAxis.
  const double l = 0.225;
  for (int i = 0; i < kNumRotors; ++i) {
    for (double deg : {-60.0, -12.5, 7.0, 36.0, 80.0}) {
      const double tilt = deg_to_rad(deg);
      const Eigen::Vector3d towards_centre = -rotor_position_B(l, i) / l;
      const Eigen::Vector3d expected =
          Eigen::AngleAxisd(tilt, towards_centre) * Eigen::Vector3d::UnitZ();
      INFO("rotor " << i + 1 << " tilt " << deg << " deg");
      CHECK(max_abs_diff(thrust_axis_B(i, tilt), expected) <= kAxisTol);
      CHECK(std::abs(thrust_axis_B(i, tilt).norm() - 1.0) <= kAxisTol);
    }
  }
}

TEST_CASE("opposite tilts make each pair parallel: a3 == a1 and a4 == a2", "[allocation]") {
  // sin is odd and cos even in IEEE arithmetic, so the axes are bitwise equal.
  for (double deg : {-40.0, -5.0, 0.0, 3.0, 20.0, 36.0}) {
    const double t = deg_to_rad(deg);
    const Eigen::Vector4d tilts = pair_tilts(t, 0.5 * t);
    CHECK(tilts == Eigen::Vector4d(t, 0.5 * t, -t, -0.5 * t));
    CHECK(thrust_axis_B(2, tilts[2]) == thrust_axis_B(0, tilts[0]));
    CHECK(thrust_axis_B(3, tilts[3]) == thrust_axis_B(1, tilts[1]));
  }
}

TEST_CASE("equal speeds at zero tilt give 4 Kf w^2 along z and no torque", "[allocation]") {
  Vehicle v = reference_vehicle();
  const double w = 600.0;
  const Eigen::Vector4d speeds = Eigen::Vector4d::Constant(w);
  const Eigen::Vector4d zero_tilts = Eigen::Vector4d::Zero();
  const double thrust = 4.0 * v.thrust_coefficient * w * w;

  SECTION("without reaction torque (Km = 0)") {
    v.torque_coefficient = 0.0;
    const Wrench wr = rotor_wrench_B(v, speeds, zero_tilts);
    CHECK(max_abs_diff(wr.f_B, Eigen::Vector3d(0, 0, thrust)) <= wrench_tol(v, w));
    CHECK(max_abs_diff(wr.tau_B, Eigen::Vector3d::Zero()) <= wrench_tol(v, w));
  }
  SECTION("with reaction torque the yaw torque still cancels: sigma sums to zero") {
    const Wrench wr = rotor_wrench_B(v, speeds, zero_tilts);
    CHECK(max_abs_diff(wr.f_B, Eigen::Vector3d(0, 0, thrust)) <= wrench_tol(v, w));
    CHECK(max_abs_diff(wr.tau_B, Eigen::Vector3d::Zero()) <= wrench_tol(v, w));
  }
}

TEST_CASE("one tilted rotor's wrench is r_i x F a_i + sigma_i Km w^2 a_i, term by term",
          "[allocation]") {
  // One rotor spinning at a time, tilted by 30 deg (s = 1/2, c = sqrt(3)/2). The cross products
  // r_i x a_i are written out by hand: (0,-lc,ls), (lc,0,ls), (0,lc,ls), (-lc,0,ls).
  const Vehicle v = reference_vehicle();
  const double l = v.arm_length, w = 500.0;
  const double F = v.thrust_coefficient * w * w, M = v.torque_coefficient * w * w;
  const double s = 0.5, c = std::sqrt(3.0) / 2.0;
  const Eigen::Vector3d axes[kNumRotors] = {{0, s, c}, {-s, 0, c}, {0, -s, c}, {s, 0, c}};
  const Eigen::Vector3d arms[kNumRotors] = {
      {0, -l * c, l * s}, {l * c, 0, l * s}, {0, l * c, l * s}, {-l * c, 0, l * s}};
  const double sigma[kNumRotors] = {+1, -1, +1, -1};
  for (int i = 0; i < kNumRotors; ++i) {
    Eigen::Vector4d speeds = Eigen::Vector4d::Zero();
    speeds[i] = w;
    const Wrench wr = rotor_wrench_B(v, speeds, Eigen::Vector4d::Constant(deg_to_rad(30.0)));
    const Eigen::Vector3d f = F * axes[i];
    const Eigen::Vector3d tau = F * arms[i] + sigma[i] * M * axes[i];
    INFO("rotor " << i + 1 << ": f " << str(wr.f_B) << " tau " << str(wr.tau_B));
    // Relative error of each component is that of the axis (kAxisTol) plus a product or two.
    CHECK(max_abs_diff(wr.f_B, f) <= 8 * kEps * F);
    CHECK(max_abs_diff(wr.tau_B, tau) <= 8 * kEps * (l * F + M));
  }
}

TEST_CASE("mixing matrix is Eq. (19) as printed", "[allocation]") {
  Eigen::Matrix4d eq19;
  eq19 << 1, 0, -1, 1,  //
      1, 1, 0, -1,      //
      1, 0, 1, 1,       //
      1, -1, 0, -1;
  CHECK(mixing_matrix() == eq19);
}

TEST_CASE("Eq. (19): dw_phi raises w2, lowers w4 and makes positive roll torque", "[allocation]") {
  const Vehicle v = reference_vehicle();
  const double w_h = level_hover_speed(v), d = 5.0;
  const Eigen::Vector4d speeds = speeds_from_mixing(w_h, 0, d, 0, 0);
  CHECK(speeds == Eigen::Vector4d(w_h, w_h + d, w_h, w_h - d));
  const Wrench wr = rotor_wrench_B(v, speeds, Eigen::Vector4d::Zero());
  // tau_x = l Kf ((w_h + d)^2 - (w_h - d)^2) = 4 l Kf w_h d; the yaw torque is second order:
  // -Km ((w_h + d)^2 + (w_h - d)^2 - 2 w_h^2) = -2 Km d^2.
  const double tau_x = 4.0 * v.arm_length * v.thrust_coefficient * w_h * d;
  CHECK(wr.tau_B.x() > 0.0);
  CHECK(wr.tau_B.x() == Approx(tau_x).epsilon(1e-12));  // difference of squares: ~1e-13 relative
  CHECK(std::abs(wr.tau_B.y()) <= wrench_tol(v, w_h));
  CHECK(wr.tau_B.z() == Approx(-2.0 * v.torque_coefficient * d * d).margin(wrench_tol(v, w_h)));
}

TEST_CASE("Eq. (19): dw_theta raises w3, lowers w1 and makes positive pitch torque",
          "[allocation]") {
  const Vehicle v = reference_vehicle();
  const double w_h = level_hover_speed(v), d = 5.0;
  const Eigen::Vector4d speeds = speeds_from_mixing(w_h, 0, 0, d, 0);
  CHECK(speeds == Eigen::Vector4d(w_h - d, w_h, w_h + d, w_h));
  const Wrench wr = rotor_wrench_B(v, speeds, Eigen::Vector4d::Zero());
  const double tau_y = 4.0 * v.arm_length * v.thrust_coefficient * w_h * d;
  CHECK(wr.tau_B.y() > 0.0);
  CHECK(wr.tau_B.y() == Approx(tau_y).epsilon(1e-12));
  CHECK(std::abs(wr.tau_B.x()) <= wrench_tol(v, w_h));
  // Rotors 1 and 3 spin with sigma = +1: +Km ((w_h + d)^2 + (w_h - d)^2 - 2 w_h^2) = +2 Km d^2.
  CHECK(wr.tau_B.z() == Approx(2.0 * v.torque_coefficient * d * d).margin(wrench_tol(v, w_h)));
}

TEST_CASE("Eq. (19): dw_psi raises w1 and w3, lowers w2 and w4 and makes positive yaw torque",
          "[allocation]") {
  const Vehicle v = reference_vehicle();
  const double w_h = level_hover_speed(v), d = 5.0;
  const Eigen::Vector4d speeds = speeds_from_mixing(w_h, 0, 0, 0, d);
  CHECK(speeds == Eigen::Vector4d(w_h + d, w_h - d, w_h + d, w_h - d));
  const Wrench wr = rotor_wrench_B(v, speeds, Eigen::Vector4d::Zero());
  // tau_z = Km (2 (w_h + d)^2 - 2 (w_h - d)^2) = 8 Km w_h d; thrust unchanged to first order.
  CHECK(wr.tau_B.z() > 0.0);
  CHECK(wr.tau_B.z() == Approx(8.0 * v.torque_coefficient * w_h * d).epsilon(1e-12));
  CHECK(std::abs(wr.tau_B.x()) <= wrench_tol(v, w_h));
  CHECK(std::abs(wr.tau_B.y()) <= wrench_tol(v, w_h));
  CHECK(wr.f_B.z() == Approx(v.thrust_coefficient * (4 * w_h * w_h + 4 * d * d)).epsilon(1e-14));
}

TEST_CASE("Eq. (19): dw_f raises all four speeds and makes no torque", "[allocation]") {
  const Vehicle v = reference_vehicle();
  const double w_h = level_hover_speed(v), d = 5.0;
  const Eigen::Vector4d speeds = speeds_from_mixing(w_h, d, 0, 0, 0);
  CHECK(speeds == Eigen::Vector4d::Constant(w_h + d));
  const Wrench wr = rotor_wrench_B(v, speeds, Eigen::Vector4d::Zero());
  CHECK(max_abs_diff(wr.tau_B, Eigen::Vector3d::Zero()) <= wrench_tol(v, w_h + d));
  CHECK(wr.f_B.z() > v.mass * v.gravity);
}

TEST_CASE("a parallel pair tilt makes a sideways force but no thrust torque", "[allocation]") {
  // theta_1 = -theta_3 = t: both axes (0, sin t, cos t); the arms' moments cancel, so with Km = 0
  // the torque is zero and the force is Kf w^2 (0, 2 sin t, 2 cos t + 2).
  Vehicle v = reference_vehicle();
  v.torque_coefficient = 0.0;
  const double w = 620.0, t = deg_to_rad(20.0);
  const double F = v.thrust_coefficient * w * w;
  const Wrench wr = rotor_wrench_B(v, Eigen::Vector4d::Constant(w), pair_tilts(t, 0.0));
  CHECK(max_abs_diff(wr.f_B, Eigen::Vector3d(0, 2 * F * std::sin(t),
                                             2 * F * std::cos(t) + 2 * F)) <= wrench_tol(v, w));
  CHECK(max_abs_diff(wr.tau_B, Eigen::Vector3d::Zero()) <= wrench_tol(v, w));
}
