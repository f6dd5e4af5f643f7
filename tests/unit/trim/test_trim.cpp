#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/sim/simulation.hpp"
#include "tiltsim/trim/envelope.hpp"
#include "tiltsim/trim/trim.hpp"
#include "tiltsim/trim/trim_equations.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

using namespace tiltsim;

namespace {

const std::string kSourceDir = TILTSIM_SOURCE_DIR;

Vehicle shipped_vehicle() { return load_vehicle(kSourceDir + "/configs/vehicle.yaml"); }

Vehicle vehicle_with_km(double km) {
  Vehicle v = shipped_vehicle();
  v.torque_coefficient = km;
  return v;
}

EulerAngles attitude_deg(double roll, double pitch, double yaw = 0.0) {
  return {deg_to_rad(roll), deg_to_rad(pitch), deg_to_rad(yaw)};
}

Trim trim_at(const Vehicle& v, const EulerAngles& a, const TrimLimits& limits = {}) {
  const TrimResult r = solve_trim(v, a, limits);
  if (!r.trim) FAIL("no trim: " << r.infeasible->reason);
  return *r.trim;
}

// Records the largest departure from the initial state over every written sample.
class DriftSink : public SampleSink {
 public:
  explicit DriftSink(const State& initial) : initial_(initial) {}
  void write(const Sample& s) override {
    position_ = std::max(position_, (s.state->p_WB - initial_.p_WB).norm());
    attitude_ = std::max(attitude_, s.state->q_WB.angularDistance(initial_.q_WB));
  }
  double position() const { return position_; }  // [m]
  double attitude() const { return attitude_; }  // [rad]

 private:
  State initial_;
  double position_ = 0.0;
  double attitude_ = 0.0;
};

// The open-loop hold of `command` at `attitude` from rest, RK4, dt = 1 ms, for `duration`.
DriftSink hold_open_loop(const Vehicle& v, const EulerAngles& attitude,
                         const ActuatorValues& command, double duration) {
  Scenario s;
  s.name = "hold";
  s.vehicle = v;
  s.sim.dt = 0.001;
  s.sim.duration = duration;
  s.sim.integrator = Integrator::kRk4;
  s.initial.p_WB = {0.0, 0.0, 1.0};
  s.initial.q_WB = quaternion_from_euler(attitude);
  OpenLoop open_loop;
  open_loop.schedule.push_back({0.0, command});
  s.control = open_loop;
  DriftSink sink(s.initial);
  const RunResult r = simulate(s, sink);
  REQUIRE_FALSE(r.failure);
  return sink;
}

}  // namespace

TEST_CASE("Km = 0: the trim is Theorems 1-2 exactly", "[trim]") {
  const Vehicle v = vehicle_with_km(0.0);
  const double m_g = v.mass * v.gravity;
  for (const double angle_deg : {-40.0, -18.0, -5.0, 3.0, 10.0, 18.0, 30.0, 44.0}) {
    const double angle = deg_to_rad(angle_deg);
    // Eq. (14): w = sqrt(m g / (4 Kf cos(theta_i / 2))) with theta_i / 2 the attitude angle.
    const double w_theorem = std::sqrt(m_g / (4.0 * v.thrust_coefficient * std::cos(angle)));
    // Closed-form Eq. (T6) evaluated in double precision: about 1e-13 rad/s and 1e-15 rad of
    // rounding; 1e-9 (the bound) leaves four decades.
    SECTION("Theorem 2, pure pitch " + std::to_string(angle_deg)) {
      const Trim t = trim_at(v, {0.0, angle, 0.0});
      CHECK_FALSE(t.unique);
      for (int i = 0; i < 4; ++i)
        CHECK(t.actuators.rotor_speeds[i] == Approx(w_theorem).margin(1e-9).epsilon(0));
      CHECK(t.actuators.tilts[1] == Approx(2.0 * angle).margin(1e-9).epsilon(0));
      CHECK(t.actuators.tilts[3] == Approx(-2.0 * angle).margin(1e-9).epsilon(0));
      CHECK(t.actuators.tilts[0] == Approx(0.0).margin(1e-9));
      CHECK(t.actuators.tilts[2] == Approx(0.0).margin(1e-9));
      CHECK(t.relative_residual <= kTrimResidualTolerance);
    }
    SECTION("Theorem 1, pure roll " + std::to_string(angle_deg)) {
      const Trim t = trim_at(v, {angle, 0.0, 0.3});
      CHECK_FALSE(t.unique);
      for (int i = 0; i < 4; ++i)
        CHECK(t.actuators.rotor_speeds[i] == Approx(w_theorem).margin(1e-9).epsilon(0));
      CHECK(t.actuators.tilts[0] == Approx(2.0 * angle).margin(1e-9).epsilon(0));
      CHECK(t.actuators.tilts[2] == Approx(-2.0 * angle).margin(1e-9).epsilon(0));
      CHECK(t.actuators.tilts[1] == Approx(0.0).margin(1e-9));
      CHECK(t.actuators.tilts[3] == Approx(0.0).margin(1e-9));
      CHECK(t.relative_residual <= kTrimResidualTolerance);
    }
  }
}

TEST_CASE(
    "Km = 0, combined roll and pitch: equal speeds in exact balance, unlike the theorems' "
    "tilts",
    "[trim]") {
  const Vehicle v = vehicle_with_km(0.0);
  const EulerAngles a = attitude_deg(15.0, 15.0);
  const Trim t = trim_at(v, a);
  CHECK_FALSE(t.unique);
  CHECK(t.relative_residual <= kTrimResidualTolerance);
  for (int i = 1; i < 4; ++i) CHECK(t.actuators.rotor_speeds[i] == t.actuators.rotor_speeds[0]);
  // theorem_hover's tilts (2 roll, 2 pitch) do not balance the force at a combined attitude.
  const Trim theorem = evaluate_trim(v, a, theorem_hover(v, a));
  CHECK(theorem.residual_force_W.norm() > 1e-3);
}

TEST_CASE("Km > 0: residuals at rounding level, checked with the dynamics", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const std::vector<EulerAngles> attitudes = {attitude_deg(0, 0),   attitude_deg(10, 0),
                                              attitude_deg(-19, 0), attitude_deg(0, 18),
                                              attitude_deg(0, -12), attitude_deg(15, 15),
                                              attitude_deg(-8, 18), attitude_deg(20, -9, 45),
                                              attitude_deg(22, 22), attitude_deg(5, -5, -120)};
  for (const EulerAngles& a : attitudes) {
    INFO("roll " << rad_to_deg(a.roll) << " pitch " << rad_to_deg(a.pitch));
    const Trim t = trim_at(v, a);
    CHECK(t.unique);
    CHECK(t.relative_residual <= kTrimResidualTolerance);
    // Independently of the trim code: the rigid-body derivative at rest at this attitude.
    State s;
    s.q_WB = quaternion_from_euler(a);
    const StateDot d = rigid_body_derivative(v, s, t.actuators);
    // An acceleration of 1e-12 g and an angular acceleration of 1e-12 m g l / I: the tolerance.
    CHECK(d.v_dot.norm() <= 1e-12 * v.gravity);
    CHECK(d.w_dot.norm() <= 1e-12 * v.mass * v.gravity * v.arm_length / v.inertia.minCoeff());
    CHECK(t.actuators.tilts[2] == -t.actuators.tilts[0]);
    CHECK(t.actuators.tilts[3] == -t.actuators.tilts[1]);
  }
}

TEST_CASE("Km > 0, pure pitch: the trim matches the closed-form reduction of docs/trim.md",
          "[trim]") {
  const Vehicle v = shipped_vehicle();
  const double k_over_l = v.torque_coefficient / (v.thrust_coefficient * v.arm_length);
  for (const double pitch_deg : {5.0, 12.0, 18.0, 19.4}) {
    const double pitch = deg_to_rad(pitch_deg);
    const Trim t = trim_at(v, {0.0, pitch, 0.0});
    // Eq. (T5) for roll 0: beta = 2 theta_2 solves sin(beta) / (3 + cos(beta)) = tan(pitch) on
    // the branch beta < acos(-1/3); bisection to the last bit, independent of the solver.
    double lo = 0.0, hi = std::acos(-1.0 / 3.0);
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (std::sin(mid) / (3.0 + std::cos(mid)) > std::tan(pitch) ? hi : lo) = mid;
    }
    const double tilt_2 = 0.5 * lo;
    INFO("pitch " << pitch_deg);
    // The solver's root and the bisection agree to rounding amplified by the problem's
    // conditioning, which grows towards the fold at 19.47 deg: 1e-9 rad holds with margin there.
    CHECK(t.actuators.tilts[1] == Approx(tilt_2).margin(1e-9).epsilon(0));
    CHECK(t.actuators.tilts[0] == Approx(0.0).margin(1e-12));
    // Eq. (T4): S13 / cos(theta_1) = S24 / cos(theta_2) (yaw), T2 - T4 = -(Km / (Kf l))
    // tan(theta_2) (T2 + T4) (roll), T1 = T3 (pitch, theta_1 = 0).
    const Eigen::Vector4d T =
        v.thrust_coefficient * t.actuators.rotor_speeds.array().square().matrix();
    const double s13 = T[0] + T[2], s24 = T[1] + T[3];
    CHECK(s13 * std::cos(t.actuators.tilts[1]) == Approx(s24).epsilon(1e-12));
    CHECK(T[1] - T[3] == Approx(-k_over_l * std::tan(t.actuators.tilts[1]) * s24).epsilon(1e-9));
    CHECK(T[0] == Approx(T[2]).epsilon(1e-12));
  }
}

TEST_CASE("Km > 0: the theorems are not an equilibrium; the difference is large at 18 deg",
          "[trim]") {
  const Vehicle v = shipped_vehicle();
  const EulerAngles a = attitude_deg(0.0, 18.0);
  const Trim t = trim_at(v, a);
  const Trim theorem = evaluate_trim(v, a, theorem_hover(v, a));
  // The theorems balance the force exactly but leave a roll and a yaw torque.
  CHECK(theorem.residual_force_W.norm() <= 1e-14);
  CHECK(std::abs(theorem.residual_torque_B.x()) > 0.01);  // [N m]
  CHECK(std::abs(theorem.residual_torque_B.z()) > 0.01);
  // Measured: theta_2 = 42.99 deg against the theorem's 36 deg; w2 542.0 against 636.4 rad/s.
  CHECK(rad_to_deg(t.actuators.tilts[1] - theorem.actuators.tilts[1]) ==
        Approx(6.9898).margin(1e-3));
  CHECK(t.actuators.rotor_speeds[1] - theorem.actuators.rotor_speeds[1] ==
        Approx(-94.373).margin(1e-2));
}

TEST_CASE("Km > 0: the trim's tilts do not depend on the size of Km, only on Km > 0", "[trim]") {
  // docs/trim.md Eq. (T4): the yaw balance reads Km (S13 / cos(theta_1) - S24 / cos(theta_2)) = 0,
  // so the thrust split, and with it the tilts, is the same for every Km > 0; only the speed
  // differences within a pair scale with Km. The theorems are not the limit Km -> 0.
  const EulerAngles a = attitude_deg(0.0, 18.0);
  const Trim shipped = trim_at(shipped_vehicle(), a);
  for (const double km : {1e-12, 1e-9, 5e-7}) {
    INFO("Km " << km);
    const Trim t = trim_at(vehicle_with_km(km), a);
    CHECK(t.actuators.tilts[1] == Approx(shipped.actuators.tilts[1]).margin(1e-9));
    CHECK(t.actuators.rotor_speeds[0] == Approx(shipped.actuators.rotor_speeds[0]).epsilon(1e-9));
  }
}

TEST_CASE("Trim equations: the analytic Jacobian matches central differences", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const TrimEquations eq(v, attitude_deg(12.0, -7.0, 30.0));
  TrimUnknowns u;
  u.thrusts = {1.1, 0.9, 1.3, 1.2};
  u.tilt_1 = 0.4;
  u.tilt_2 = -0.3;
  const Matrix6d J = eq.jacobian(u);
  const Vector6d x = pack(u);
  for (int j = 0; j < 6; ++j) {
    const double h = 1e-5;
    Vector6d xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const Vector6d fd = (eq.residual(unpack(xp)) - eq.residual(unpack(xm))) / (2.0 * h);
    // Central differences err by h^2 / 6 |r'''| ~ 1e-10 plus rounding eps |r| / h ~ 1e-11 [N].
    for (int i = 0; i < 6; ++i) CHECK(J(i, j) == Approx(fd[i]).margin(1e-8));
  }
}

TEST_CASE("Trim equations: the residual is the rotor_wrench_B balance", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const EulerAngles a = attitude_deg(-6.0, 11.0, 70.0);
  const TrimEquations eq(v, a);
  TrimUnknowns u;
  u.thrusts = {1.0, 1.25, 0.8, 1.1};
  u.tilt_1 = -0.2;
  u.tilt_2 = 0.5;
  const Vector6d r = eq.residual(u);
  const Trim direct = evaluate_trim(v, a, actuators_from_unknowns(v, u));
  // The same sums in a different order: a few eps of the 1 N terms.
  for (int i = 0; i < 3; ++i) {
    CHECK(r[i] == Approx(direct.residual_force_W[i]).margin(1e-14));
    CHECK(r[3 + i] * v.arm_length == Approx(direct.residual_torque_B[i]).margin(1e-14));
  }
  CHECK(pack(unpack(pack(u))) == pack(u));
}

TEST_CASE("A trim fed as an open-loop command with RK4 stays put for 10 s", "[trim]") {
  const Vehicle v = shipped_vehicle();
  for (const EulerAngles& a :
       {attitude_deg(0.0, 18.0), attitude_deg(10.0, 0.0), attitude_deg(12.0, -15.0, 30.0)}) {
    INFO("roll " << rad_to_deg(a.roll) << " pitch " << rad_to_deg(a.pitch));
    const DriftSink held = hold_open_loop(v, a, trim_at(v, a).actuators, 10.0);
    CHECK(held.position() < 1e-3);  // the bound [m]
    CHECK(held.attitude() < 1e-6);  // [rad]
  }
  // The theorems' operating point at the same 18 deg pitch leaves it at once.
  const EulerAngles a = attitude_deg(0.0, 18.0);
  const DriftSink theorem = hold_open_loop(v, a, theorem_hover(v, a), 1.0);
  CHECK(theorem.position() > 1e-3);
}

TEST_CASE("Infeasible: beyond the fold there is no equilibrium; nearest at asin(1/3)", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const TrimResult r = solve_trim(v, attitude_deg(0.0, 25.0));
  REQUIRE_FALSE(r.trim);
  REQUIRE(r.infeasible);
  CHECK(r.infeasible->failure == TrimFailure::kNoEquilibrium);
  CHECK_THAT(r.infeasible->reason, Catch::Contains("no equilibrium"));
  REQUIRE(r.infeasible->nearest);
  // docs/trim.md Eq. (T5): pure pitch can be held up to asin(1/3) = 19.47 deg for any Km > 0;
  // the ray is resolved to 1e-7 of 25 deg.
  CHECK(r.infeasible->nearest->attitude.pitch ==
        Approx(std::asin(1.0 / 3.0)).margin(1e-7 * deg_to_rad(25.0)));
  CHECK(r.infeasible->nearest->attitude.pitch <= std::asin(1.0 / 3.0));
  CHECK(r.infeasible->nearest->relative_residual <= kTrimResidualTolerance);
}

TEST_CASE("Infeasible: a tilt limit binds", "[trim]") {
  const Vehicle v = shipped_vehicle();
  TrimLimits limits;
  limits.tilt_min = deg_to_rad(-30.0);
  limits.tilt_max = deg_to_rad(30.0);
  const TrimResult r = solve_trim(v, attitude_deg(0.0, 15.0), limits);  // needs 32.97 deg
  REQUIRE(r.infeasible);
  CHECK(r.infeasible->failure == TrimFailure::kTiltLimit);
  CHECK_THAT(r.infeasible->reason, Catch::Contains("tilt limit") && Catch::Contains("rotor 2"));
  REQUIRE(r.infeasible->nearest);
  // At the nearest attitude the tilt is at the limit, to the ray's resolution times the slope
  // d(theta_2)/d(pitch) ~ 3.
  CHECK(rad_to_deg(r.infeasible->nearest->actuators.tilts[1]) == Approx(30.0).margin(1e-4));
  CHECK_THAT(r.infeasible->nearest_reason, Catch::Contains("tilt limit"));
}

TEST_CASE("Infeasible: negative w^2 needed (large Km / (Kf l))", "[trim]") {
  // Km / (Kf l) = 2.98: the roll-torque balance needs T2 - T4 = -2.98 tan(theta_2) (T2 + T4), so
  // T2 < 0 beyond theta_2 = atan(1 / 2.98) = 18.53 deg.
  const Vehicle v = vehicle_with_km(2e-6);
  const TrimResult r = solve_trim(v, attitude_deg(0.0, 15.0));
  REQUIRE(r.infeasible);
  CHECK(r.infeasible->failure == TrimFailure::kSpeedLimit);
  CHECK_THAT(r.infeasible->reason, Catch::Contains("rotor 2 needs w^2"));
  REQUIRE(r.infeasible->nearest);
  const double k_over_l = v.torque_coefficient / (v.thrust_coefficient * v.arm_length);
  CHECK(r.infeasible->nearest->actuators.tilts[1] ==
        Approx(std::atan(1.0 / k_over_l)).margin(1e-5));
  CHECK(r.infeasible->nearest->actuators.rotor_speeds[1] < 5.0);  // [rad/s], of ~600
}

TEST_CASE("Infeasible: speed limits, including one that forbids even level hover", "[trim]") {
  const Vehicle v = shipped_vehicle();
  TrimLimits limits;
  limits.speed_max = 680.0;  // the 18 deg trim needs 690.8 rad/s on rotors 1 and 3
  const TrimResult r = solve_trim(v, attitude_deg(0.0, 18.0), limits);
  REQUIRE(r.infeasible);
  CHECK(r.infeasible->failure == TrimFailure::kSpeedLimit);
  REQUIRE(r.infeasible->nearest);
  CHECK(r.infeasible->nearest->actuators.rotor_speeds.maxCoeff() == Approx(680.0).margin(1e-3));

  limits.speed_max = 600.0;  // level hover needs 620.6 rad/s
  const TrimResult none = solve_trim(v, attitude_deg(0.0, 5.0), limits);
  REQUIRE(none.infeasible);
  CHECK_FALSE(none.infeasible->nearest);
  CHECK_THAT(none.infeasible->nearest_reason, Catch::Contains("not even level hover"));
}

TEST_CASE("Km = 0: beyond 45 deg of pitch the tilt would reach 90 deg", "[trim]") {
  const TrimResult r = solve_trim(vehicle_with_km(0.0), attitude_deg(0.0, 50.0));
  REQUIRE(r.infeasible);
  CHECK(r.infeasible->failure == TrimFailure::kTiltLimit);
  REQUIRE(r.infeasible->nearest);
  CHECK(r.infeasible->nearest->attitude.pitch == Approx(deg_to_rad(45.0)).margin(1e-6));
}

TEST_CASE("Trim schedule: exact at the keys, interpolation error as measured", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const std::vector<AttitudeKey> keys = {{0.0, attitude_deg(0.0, 0.0)},
                                         {1.0, attitude_deg(0.0, 0.0)},
                                         {4.0, attitude_deg(0.0, 18.0)},
                                         {6.0, attitude_deg(5.0, 18.0)}};
  const TrimSchedule schedule(v, keys);
  for (const AttitudeKey& k : keys) {
    const ActuatorValues at = schedule.at(k.t);
    const Trim exact = trim_at(v, k.attitude);
    CHECK((at.rotor_speeds - exact.actuators.rotor_speeds).cwiseAbs().maxCoeff() == 0.0);
    CHECK((at.tilts - exact.actuators.tilts).cwiseAbs().maxCoeff() == 0.0);
  }
  CHECK(schedule.at(-1.0).rotor_speeds == schedule.at(0.0).rotor_speeds);
  CHECK(schedule.at(100.0).tilts == schedule.at(6.0).tilts);
  // 0.1 deg node spacing, measured at every interval's midpoint: docs/trim.md lists 0.008 rad/s
  // and 0.0015 deg for the paper's ramp (error ~ spacing^2).
  const TrimInterpolationError& e = schedule.interpolation_error();
  CHECK(e.rotor_speed < 0.02);
  CHECK(rad_to_deg(e.tilt) < 0.003);
  // Anywhere in between, the interpolated trim is within the measured midpoint error of the
  // exact one (midpoints are where linear interpolation errs most; 1.5 for the curvature's
  // variation across an interval).
  const Reference reference({{0.0, {0, 0, 0}}}, keys);
  for (double t = 1.0; t < 6.0; t += 0.0137) {
    const ActuatorValues at = schedule.at(t);
    const Trim exact = trim_at(v, reference.at(t).attitude);
    CHECK((at.rotor_speeds - exact.actuators.rotor_speeds).cwiseAbs().maxCoeff() <=
          1.5 * e.rotor_speed);
    CHECK((at.tilts - exact.actuators.tilts).cwiseAbs().maxCoeff() <= 1.5 * e.tilt);
  }
}

TEST_CASE("Trim schedule: an attitude without a trim is reported at its entry", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const std::vector<AttitudeKey> keys = {{0.0, attitude_deg(0.0, 0.0)},
                                         {2.0, attitude_deg(0.0, 25.0)}};
  try {
    const TrimSchedule schedule(v, keys);
    FAIL("expected TrimScheduleError");
  } catch (const TrimScheduleError& e) {
    CHECK(e.key_index() == 1);
    CHECK_THAT(std::string(e.what()), Catch::Contains("on the ramp from attitude entry 0") &&
                                          Catch::Contains("no equilibrium") &&
                                          Catch::Contains("nearest attitude that can be held"));
  }
}

TEST_CASE("Config: hover: trim, and an attitude entry without a trim is a located error",
          "[trim][config]") {
  const std::filesystem::path dir = tiltsim::test::scratch_root() / "tiltsim_test_trim_config";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad_trim.yaml").string();
  {
    std::ofstream f(path);
    f << "vehicle: " << kSourceDir << "/configs/vehicle.yaml\n"
      << "gains: " << kSourceDir << "/configs/gains.yaml\n"
      << "controller: {hover: trim}\n"
      << "sim: {dt: 0.001, duration: 1.0}\n"
      << "reference:\n"
      << "  waypoints:\n"
      << "    - {t: 0.0, position: [0, 0, 1]}\n"
      << "  attitude:\n"
      << "    - {t: 0.0, pitch_deg: 0.0}\n"
      << "    - {t: 1.0, pitch_deg: 10.0}\n"
      << "    - {t: 2.0, pitch_deg: 30.0}\n";
  }
  try {
    load_scenario(path);
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::StartsWith(path + ":11:7: reference.attitude[2]: "
                                                               "no trim at roll 0 deg, pitch"));
  }
  std::filesystem::remove_all(dir);

  const Scenario s = load_scenario(kSourceDir + "/scenarios/paper_pitch18_trim.yaml");
  const ClosedLoop& c = std::get<ClosedLoop>(s.control);
  CHECK(c.hover == HoverMode::kTrim);
  // The loader stores no schedule; the one it validated is the one a run of this scenario gets.
  const std::shared_ptr<const TrimSchedule> trim =
      shared_trim_schedule(s.vehicle, c.reference.attitude(), trim_limits(s.vehicle));
  REQUIRE(trim);
  CHECK(trim->node_count() > 100);
}

TEST_CASE("Trim schedule cache: one computation per distinct input, never a stale one", "[trim]") {
  const Vehicle v = shipped_vehicle();
  const std::vector<AttitudeKey> keys = {{0.0, attitude_deg(0.0, 0.0)},
                                         {1.0, attitude_deg(0.0, 2.0)}};
  const auto first = shared_trim_schedule(v, keys, trim_limits(v));
  CHECK(shared_trim_schedule(v, keys, trim_limits(v)) == first);  // computed once
  // Any changed input is another entry, with the trims of its own input.
  Vehicle heavier = v;
  heavier.mass *= 1.05;
  const auto heavy = shared_trim_schedule(heavier, keys, trim_limits(heavier));
  CHECK(heavy != first);
  CHECK(heavy->at(1.0).rotor_speeds == trim_at(heavier, keys[1].attitude).actuators.rotor_speeds);
  std::vector<AttitudeKey> steeper = keys;
  steeper[1].attitude.pitch = deg_to_rad(3.0);
  CHECK(shared_trim_schedule(v, steeper, trim_limits(v)) != first);
  TrimLimits narrower = trim_limits(v);
  narrower.tilt_max = deg_to_rad(60.0);
  CHECK(shared_trim_schedule(v, keys, narrower) != first);
  // -0 and +0, equal as numbers, are told apart (trigonometry does).
  std::vector<AttitudeKey> signed_zero = keys;
  signed_zero[0].attitude.yaw = -0.0;
  CHECK(shared_trim_schedule(v, signed_zero, trim_limits(v)) != first);
  // Each result is that of a fresh schedule.
  const TrimSchedule fresh(v, keys, trim_limits(v));
  CHECK(first->at(0.5).rotor_speeds == fresh.at(0.5).rotor_speeds);
  CHECK(first->at(0.5).tilts == fresh.at(0.5).tilts);
}

namespace {

// The figures of scripts/paper_metrics.py, over every step.
class PaperMetricsSink : public SampleSink {
 public:
  void write(const Sample& s) override {
    const EulerAngles e = euler_from_quaternion(s.state->q_WB);
    const ReferenceSample& r = *s.reference;
    if (s.t >= 3.0) {
      max_roll_ = std::max(max_roll_, std::abs(e.roll));
      max_yaw_ = std::max(max_yaw_, std::abs(e.yaw));
    }
    if (s.t >= 4.0)
      max_pitch_error_ = std::max(max_pitch_error_, std::abs(e.pitch - r.attitude.pitch));
    final_position_error_ = (s.state->p_WB - r.p).norm();
    final_pitch_error_ = e.pitch - r.attitude.pitch;
  }
  double max_roll_ = 0.0, max_yaw_ = 0.0, max_pitch_error_ = 0.0;  // [rad]
  double final_position_error_ = 0.0;                              // [m]
  double final_pitch_error_ = 0.0;                                 // [rad]
};

PaperMetricsSink fly(const std::string& scenario) {
  const Scenario s = load_scenario(kSourceDir + "/scenarios/" + scenario);
  PaperMetricsSink sink;
  const RunResult r = simulate(s, sink);
  REQUIRE_FALSE(r.failure);
  return sink;
}

}  // namespace

TEST_CASE("The paper mission with hover: trim holds the reference tightly", "[trim][simulation]") {
  const PaperMetricsSink trim = fly("paper_pitch18_trim.yaml");
  // The bounds. Measured (docs/trim.md): 6.2e-5 m, -0.002 deg, 0.267 deg, 0.226 deg.
  CHECK(trim.final_position_error_ < 0.02);
  CHECK(std::abs(rad_to_deg(trim.final_pitch_error_)) < 0.2);
  CHECK(rad_to_deg(trim.max_roll_) < 0.5);
  CHECK(rad_to_deg(trim.max_yaw_) < 0.5);

  // The same mission with the theorems' feedforward misses the pitch bound (measured -1.70 deg)
  // and the position bound (5.7 cm): the bounds need the trim.
  const PaperMetricsSink theorem = fly("paper_pitch18.yaml");
  CHECK(std::abs(rad_to_deg(theorem.final_pitch_error_)) > 1.0);
  CHECK(theorem.final_position_error_ > 0.02);
}

TEST_CASE("Envelope: grid, symmetry and the level-hover point", "[trim][envelope]") {
  const Vehicle v = shipped_vehicle();
  const EnvelopeGrid grid{30.0, 5.0};
  const std::vector<double> axis = envelope_axis(grid);
  REQUIRE(axis.size() == 13);
  CHECK(axis.front() == -30.0);
  CHECK(axis[6] == 0.0);
  CHECK(envelope_axis({1.0, 0.1})[13] == 0.3);  // rounded, not 0.30000000000000004
  const std::vector<EnvelopePoint> points = compute_envelope(v, grid);
  REQUIRE(points.size() == 169);
  auto at = [&](double roll, double pitch) -> const EnvelopePoint& {
    for (const EnvelopePoint& p : points) {
      if (p.roll_deg == roll && p.pitch_deg == pitch) return p;
    }
    FAIL("no grid point");
    return points.front();
  };
  CHECK(at(0, 0).result.trim);
  CHECK(at(0, 15).result.trim);
  CHECK(at(20, 20).result.trim);       // the diagonal reaches 22.2 deg
  CHECK_FALSE(at(0, 20).result.trim);  // pure pitch ends at 19.47 deg
  CHECK(at(0, 20).result.infeasible->failure == TrimFailure::kNoEquilibrium);
  // The balance is symmetric under roll -> -roll and pitch -> -pitch.
  for (const EnvelopePoint& p : points) {
    CHECK(at(-p.roll_deg, p.pitch_deg).result.trim.has_value() == p.result.trim.has_value());
    CHECK(at(p.roll_deg, -p.pitch_deg).result.trim.has_value() == p.result.trim.has_value());
  }
}

TEST_CASE("the vehicle's tilt and rotor-speed limits bind the trim") {
  tiltsim::Vehicle vehicle =
      tiltsim::load_vehicle(std::string(TILTSIM_SOURCE_DIR) + "/configs/vehicle.yaml");
  const tiltsim::EulerAngles pitch18{0.0, tiltsim::deg_to_rad(18.0), 0.0};
  // Unlimited, the 18 deg pitch hover needs theta_2 = 42.99 deg (docs/trim.md).
  REQUIRE(tiltsim::solve_trim(vehicle, pitch18, tiltsim::trim_limits(vehicle)).trim);

  vehicle.actuators.max_tilt = tiltsim::deg_to_rad(40.0);
  const tiltsim::TrimResult tilt_bound =
      tiltsim::solve_trim(vehicle, pitch18, tiltsim::trim_limits(vehicle));
  REQUIRE(tilt_bound.infeasible);
  CHECK(tilt_bound.infeasible->failure == tiltsim::TrimFailure::kTiltLimit);

  vehicle.actuators.max_tilt = tiltsim::ActuatorParams::kNone;
  vehicle.actuators.max_rotor_speed = 680.0;  // below the 690.8 rad/s rotors 1 and 3 need
  const tiltsim::TrimResult speed_bound =
      tiltsim::solve_trim(vehicle, pitch18, tiltsim::trim_limits(vehicle));
  REQUIRE(speed_bound.infeasible);
  CHECK(speed_bound.infeasible->failure == tiltsim::TrimFailure::kSpeedLimit);
}

TEST_CASE("Trim schedule: the node budget bounds a schedule that swings at every entry", "[trim]") {
  const Vehicle v = shipped_vehicle();
  // The paper's ramp to 18 deg keeps the 0.1 deg spacing: 180 nodes between its keys.
  const std::vector<AttitudeKey> ramp = {
      {0.0, attitude_deg(0.0, 0.0)}, {1.0, attitude_deg(0.0, 0.0)}, {4.0, attitude_deg(0.0, 18.0)}};
  const TrimSchedule paper(v, ramp, trim_limits(v));
  CHECK(paper.node_spacing() == kTrimScheduleSpacing);
  CHECK(paper.node_count() == 3 + 179);
  // 100 entries swinging +-15 deg of roll: 300 intervals each at 0.1 deg, 99 x 299 nodes between
  // the keys, above the budget: the spacing widens so that they stay within it.
  std::vector<AttitudeKey> swing;
  for (int k = 0; k < 100; ++k) {
    swing.push_back({0.01 * k, attitude_deg(k % 2 == 0 ? 15.0 : -15.0, 0.0)});
  }
  const TrimSchedule bounded(v, swing, trim_limits(v));
  CHECK(bounded.node_spacing() > kTrimScheduleSpacing);
  CHECK(bounded.node_count() <= swing.size() + kTrimScheduleNodeBudget + swing.size());
  CHECK(bounded.node_count() > kTrimScheduleNodeBudget / 2);
  // Still the exact trim at every key, and the interpolation error measured.
  for (const AttitudeKey& key : swing) {
    const TrimResult exact = solve_trim(v, key.attitude, trim_limits(v));
    REQUIRE(exact.trim);
    CHECK(bounded.at(key.t).tilts == exact.trim->actuators.tilts);
  }
  // 99 x 299 = 29 601 nodes for 20 000: a spacing of about 0.15 deg, whose error is still measured.
  CHECK(bounded.node_spacing() == Approx(kTrimScheduleSpacing * 29'601.0 / 20'000.0));
  CHECK(bounded.interpolation_error().tilt > 0.0);
}
