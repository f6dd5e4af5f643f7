// Reference trajectories: minimum-jerk position segments between waypoints and the linear
// hover-attitude schedule, with their derivatives and the holds outside the schedule.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "tiltsim/control/reference.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::kEps;
using tiltsim::test::max_abs_diff;
using tiltsim::test::str;

namespace {

const Eigen::Vector3d kP0(0.1, 0.05, 0.0), kP1(0.1, 0.05, 1.0), kP2(6.5, 0.3, 1.0);

// The paper's waypoints, starting at t = 0.5 s so that "before the first" is a real interval.
Reference paper_like_reference() {
  return Reference(
      {{0.5, kP0}, {3.0, kP1}, {4.0, kP1}, {9.0, kP2}},
      {{1.0, euler_deg(0, 0, 0)}, {4.0, euler_deg(0, 18, 30)}, {6.0, euler_deg(-10, 18, 30)}});
}

// Rounding of s(tau) and its derivatives: polynomials of degree <= 5 in tau in [0, 1] with
// coefficients <= 180, times a waypoint difference of size <= 6.4 m: 1e-13 is ~50 ulp of that.
constexpr double kPolyTol = 1e-13;

}  // namespace

TEST_CASE("minimum-jerk segments start and end at rest on their waypoints", "[reference]") {
  const Reference ref = paper_like_reference();
  // At a waypoint's own time the segment that starts there is used: tau = 0 gives s = 0,
  // s' = s'' = 0 exactly.
  const Waypoint starts[] = {{0.5, kP0}, {3.0, kP1}, {4.0, kP1}};
  for (const Waypoint& w : starts) {
    const ReferenceSample r = ref.at(w.t);
    INFO("t = " << w.t);
    CHECK(r.p == w.position);
    CHECK(r.v == Eigen::Vector3d::Zero());
    CHECK(r.a == Eigen::Vector3d::Zero());
  }
  // Approaching the end of a segment from inside: 1 - tau = e gives
  // |p - p1| = (10 e^3 + ...) |dp|, |v| = 30 e^2 |dp| / T, |a| = 60 e |dp| / T^2.
  const double e = 1e-6;
  const double T = 5.0, t = 9.0 - e * T;
  const ReferenceSample r = ref.at(t);
  const double dp = (kP2 - kP1).norm();
  CHECK((r.p - kP2).norm() <= 11 * e * e * e * dp + kPolyTol);
  CHECK(r.v.norm() <= 31 * e * e * dp / T + kPolyTol);
  CHECK(r.a.norm() <= 61 * e * dp / (T * T) + kPolyTol);
}

TEST_CASE("minimum-jerk midpoint is halfway with the peak speed 15/8 dp/T and zero acceleration",
          "[reference]") {
  const Reference ref = paper_like_reference();
  const double T = 5.0;
  const ReferenceSample r = ref.at(4.0 + 0.5 * T);
  // s(1/2) = 1/8 (10 - 7.5 + 1.5) = 1/2 and s''(1/2) = 0 exactly in binary arithmetic.
  CHECK(max_abs_diff(r.p, kP1 + 0.5 * (kP2 - kP1)) <= kPolyTol);
  CHECK(max_abs_diff(r.v, (15.0 / 8.0) * (kP2 - kP1) / T) <= kPolyTol);
  CHECK(r.a == Eigen::Vector3d::Zero());
}

TEST_CASE("minimum-jerk velocity and acceleration are the derivatives of the position",
          "[reference]") {
  // Central differences with h = 1e-4 s. On the shortest moving segment (T = 2.5 s, |dp| = 1 m)
  // |p'''| <= 60 / T^3 = 3.8 m/s^3 and |p''''| <= 360 / T^4 = 9.2 m/s^4, so the truncation is
  // <= h^2 9.2 / 6 = 1.5e-8; rounding eps |p| / h ~ 1e-11: 1e-6 bounds both.
  const Reference ref = paper_like_reference();
  const double h = 1e-4;
  for (double t : {0.9, 1.7, 2.5, 4.3, 6.1, 8.8}) {
    const ReferenceSample r = ref.at(t), before = ref.at(t - h), after = ref.at(t + h);
    INFO("t = " << t << " v " << str(r.v) << " a " << str(r.a));
    CHECK(max_abs_diff(r.v, (after.p - before.p) / (2 * h)) <= 1e-6);
    CHECK(max_abs_diff(r.a, (after.v - before.v) / (2 * h)) <= 1e-6);
  }
}

TEST_CASE("the position reference is held before the first and after the last waypoint",
          "[reference]") {
  const Reference ref = paper_like_reference();
  for (double t : {0.0, 0.25, 0.4999}) {
    const ReferenceSample r = ref.at(t);
    CHECK(r.p == kP0);
    CHECK(r.v == Eigen::Vector3d::Zero());
    CHECK(r.a == Eigen::Vector3d::Zero());
  }
  for (double t : {9.0, 9.5, 100.0}) {
    const ReferenceSample r = ref.at(t);
    CHECK(r.p == kP2);
    CHECK(r.v == Eigen::Vector3d::Zero());
    CHECK(r.a == Eigen::Vector3d::Zero());
  }
}

TEST_CASE("a single waypoint is a constant reference", "[reference]") {
  const Reference ref({{0.0, kP1}}, {{0.0, {}}});
  for (double t : {0.0, 3.0, 50.0}) {
    CHECK(ref.at(t).p == kP1);
    CHECK(ref.at(t).v == Eigen::Vector3d::Zero());
  }
}

TEST_CASE("the attitude reference is linear between entries with a constant rate", "[reference]") {
  const Reference ref = paper_like_reference();
  // Between t = 1 and 4: pitch 0 -> 18 deg and yaw 0 -> 30 deg; between 4 and 6: roll 0 -> -10.
  const ReferenceSample r = ref.at(2.0);  // a third of the way
  const double tol = 4 * kEps;            // one lerp: a product and a sum of values <= 1 rad
  CHECK(r.attitude.roll == 0.0);
  CHECK(r.attitude.pitch == Approx(deg_to_rad(6.0)).margin(tol));
  CHECK(r.attitude.yaw == Approx(deg_to_rad(10.0)).margin(tol));
  CHECK(r.attitude_rate.roll == 0.0);
  CHECK(r.attitude_rate.pitch == Approx(deg_to_rad(18.0) / 3.0).margin(tol));
  CHECK(r.attitude_rate.yaw == Approx(deg_to_rad(30.0) / 3.0).margin(tol));

  const ReferenceSample s = ref.at(5.5);
  CHECK(s.attitude.roll == Approx(deg_to_rad(-7.5)).margin(tol));
  CHECK(s.attitude.pitch == Approx(deg_to_rad(18.0)).margin(tol));
  CHECK(s.attitude_rate.roll == Approx(deg_to_rad(-10.0) / 2.0).margin(tol));
  CHECK(s.attitude_rate.pitch == 0.0);
  // At an entry's time the entry's own value holds.
  CHECK(ref.at(4.0).attitude.pitch == deg_to_rad(18.0));
  CHECK(ref.at(4.0).attitude.roll == 0.0);
}

TEST_CASE("the attitude reference is held before the first and after the last entry, rate zero",
          "[reference]") {
  const Reference ref = paper_like_reference();
  const ReferenceSample before = ref.at(0.5);
  CHECK(before.attitude.pitch == 0.0);
  CHECK(before.attitude_rate.pitch == 0.0);
  for (double t : {6.0, 7.0, 1000.0}) {
    const ReferenceSample r = ref.at(t);
    CHECK(r.attitude.roll == deg_to_rad(-10.0));
    CHECK(r.attitude.pitch == deg_to_rad(18.0));
    CHECK(r.attitude.yaw == deg_to_rad(30.0));
    CHECK(r.attitude_rate.roll == 0.0);
    CHECK(r.attitude_rate.pitch == 0.0);
    CHECK(r.attitude_rate.yaw == 0.0);
  }
}
