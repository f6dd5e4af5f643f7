// model/wind.hpp and rotor_drag.hpp: the gust shape, the MIL-F-8785C low-altitude values, the
// turbulence axes, the rotor H-force, the still-air identity of the in-wind derivatives, and the
// environment keys of the loader. The statistics of the Dryden filters are in
// tests/verification/test_wind.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/paper_dynamics.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/model/rotor_drag.hpp"
#include "tiltsim/model/wind.hpp"

using namespace tiltsim;

namespace {

const std::string kSource = TILTSIM_SOURCE_DIR;

Scenario scenario_with(const std::string& environment) {
  return load_scenario_text(R"(vehicle: ../configs/vehicle.yaml
sim: {dt: 0.001, duration: 1.0}
open_loop:
  - {t: 0.0, rotor_speeds: [620, 620, 620, 620], tilt_deg: [0, 0, 0, 0]}
)" + environment,
                            kSource + "/scenarios/t.yaml");
}

std::string scenario_error(const std::string& environment) {
  try {
    scenario_with(environment);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a gust is the full 1 - cos over its duration, zero outside") {
  const Gust g{2.0, 0.5, {3.0, -1.0, 0.5}};
  CHECK(gust_velocity(g, 1.999) == Eigen::Vector3d::Zero());
  CHECK(gust_velocity(g, 2.0) == Eigen::Vector3d::Zero());
  CHECK(gust_velocity(g, 2.25) == g.amplitude);  // the peak, 1 - cos(pi) = 2 exactly
  CHECK(gust_velocity(g, 2.5).norm() < 1e-15);   // 1 - cos(2 pi): rounding only
  CHECK(gust_velocity(g, 2.501) == Eigen::Vector3d::Zero());
  for (const double offset : {0.05, 0.125, 0.2, 0.3, 0.41}) {
    const double t = 2.0 + offset;
    const double s = t - 2.0;  // as the gust computes it
    const Eigen::Vector3d expected = 0.5 * (1.0 - std::cos(2.0 * kPi * s / 0.5)) * g.amplitude;
    CHECK(gust_velocity(g, t) == expected);  // Eq. (W3) bit for bit
    CHECK((gust_velocity(g, t) - 0.5 * (1.0 - std::cos(4.0 * kPi * offset)) * g.amplitude).norm() <
          1e-14);
    CHECK((gust_velocity(g, t) - gust_velocity(g, 2.5 - offset)).norm() < 1e-14);  // symmetric
  }
}

TEST_CASE("MIL-F-8785C low altitude: L and sigma from w20 and h, h clamped to [10, 1000] ft") {
  const double w20 = 15.0;  // [m/s]
  // h = 100 ft: d = 0.177 + 0.0823 = 0.2593; L_u = 100 / d^1.2 ft, sigma_u = sigma_w / d^0.4.
  const DrydenSettings s = mil_f_8785c_low_altitude(w20, 100.0 * kFoot);
  const double d = 0.2593;
  CHECK(s.length_scale.z() == Approx(100.0 * 0.3048).epsilon(1e-14));
  CHECK(s.length_scale.x() == Approx(100.0 / std::pow(d, 1.2) * 0.3048).epsilon(1e-14));
  CHECK(s.length_scale.y() == s.length_scale.x());
  CHECK(s.sigma.z() == Approx(1.5).epsilon(1e-14));
  CHECK(s.sigma.x() == Approx(1.5 / std::pow(d, 0.4)).epsilon(1e-14));
  CHECK(s.sigma.y() == s.sigma.x());
  // Below 10 ft the 10 ft values: L_w = 3.048 m, L_u = 23.05 m, sigma_u / sigma_w = 1.963.
  const DrydenSettings low = mil_f_8785c_low_altitude(w20, 1.0);
  CHECK(low.length_scale.z() == Approx(3.048).epsilon(1e-14));
  CHECK(low.length_scale.x() == Approx(23.05).epsilon(1e-3));
  CHECK(low.sigma.x() / low.sigma.z() == Approx(1.963).epsilon(1e-3));
  CHECK(low.length_scale == mil_f_8785c_low_altitude(w20, 3.048).length_scale);
  CHECK(mil_f_8785c_low_altitude(w20, 2000.0).length_scale ==
        mil_f_8785c_low_altitude(w20, 304.8).length_scale);
}

TEST_CASE("the turbulence axes: u along the horizontal mean wind, w up") {
  const Eigen::Matrix3d R0 = turbulence_axes_W(Eigen::Vector3d::Zero());
  CHECK(R0 == Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d R = turbulence_axes_W({0.0, 4.0, 1.0});
  CHECK(R.col(0) == Eigen::Vector3d(0, 1, 0));
  CHECK(R.col(1) == Eigen::Vector3d(-1, 0, 0));
  CHECK(R.col(2) == Eigen::Vector3d(0, 0, 1));
  CHECK(default_turbulence_airspeed({3.0, 4.0, 0.0}) == 5.0);
  CHECK(default_turbulence_airspeed({0.3, 0.0, 0.0}) == kMinTurbulenceAirspeed);
}

TEST_CASE("a wind of zero gives the still-air derivative bit for bit") {
  Vehicle v = load_vehicle(kSource + "/configs/vehicle.yaml");
  v.linear_drag = {0.25, 0.3, 0.35};
  State s;
  s.v_WB = {1.5, -0.7, 0.2};
  s.w_WB_B = {0.1, -0.2, 0.3};
  s.q_WB = quaternion_from_euler({0.1, -0.2, 0.3});
  s.actuators.rotor_speeds << 600, 610, 620, 630;
  const Wrench rotors = rotor_wrench_B(v, s.actuators.rotor_speeds, s.actuators.tilts);
  const StateDot a = rigid_body_derivative(v, s, rotors);
  const StateDot b = rigid_body_derivative_in_wind(v, s, rotors, Eigen::Vector3d::Zero());
  CHECK(a.v_dot == b.v_dot);
  CHECK(a.w_dot == b.w_dot);
  const StateDot p = paper_derivative(v, s, s.actuators, Eigen::Vector3d::Zero());
  const StateDot q = paper_derivative_in_wind(v, s, s.actuators, Eigen::Vector3d::Zero(),
                                              Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  CHECK(p.v_dot == q.v_dot);
  CHECK(p.w_dot == q.w_dot);
  // In a wind equal to the vehicle's velocity the drag vanishes.
  Vehicle no_drag = v;
  no_drag.linear_drag.setZero();
  CHECK((rigid_body_derivative_in_wind(v, s, rotors, s.v_WB).v_dot -
         rigid_body_derivative(no_drag, s, rotors).v_dot)
            .norm() < 1e-15);
}

TEST_CASE("rotor drag: -k w_i times the in-plane airspeed at each hub") {
  Vehicle v = load_vehicle(kSource + "/configs/vehicle.yaml");
  v.rotor_drag_coefficient = 1e-4;
  ActuatorValues u;
  u.rotor_speeds << 600, 610, 620, 610;
  const double sum = 600 + 610 + 620 + 610;
  // Level, untilted, no rotation, airspeed along x: every H-force is along -x; the torques of
  // rotors 2 and 4 (equal speeds, opposite arms) cancel, those of rotors 1 and 3 are zero.
  const Wrench h = rotor_drag_wrench_B(v, u, {2.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  CHECK(h.f_B.x() == Approx(-1e-4 * sum * 2.0).epsilon(1e-14));
  CHECK(h.f_B.y() == 0.0);
  CHECK(h.f_B.z() == 0.0);
  CHECK(h.tau_B.norm() < 1e-15);
  // Along the rotor axes (untilted: z) there is no H-force.
  CHECK(rotor_drag_wrench_B(v, u, {0.0, 0.0, 3.0}, Eigen::Vector3d::Zero()).f_B.norm() == 0.0);
  // Tilted rotor 1 (axis (0, s, c)): only the part of the airspeed in its plane.
  ActuatorValues one;
  one.rotor_speeds << 500, 0, 0, 0;
  one.tilts << 0.3, 0, 0, 0;
  const Eigen::Vector3d a = thrust_axis_B(0, 0.3);
  const Eigen::Vector3d v_air(0.0, 1.0, 1.0);
  const Eigen::Vector3d expected = -1e-4 * 500 * (v_air - a.dot(v_air) * a);
  const Wrench t = rotor_drag_wrench_B(v, one, v_air, Eigen::Vector3d::Zero());
  CHECK((t.f_B - expected).norm() < 1e-15);
  CHECK((t.tau_B - rotor_position_B(v.arm_length, 0).cross(expected)).norm() < 1e-15);
  // A yaw rate moves the hubs: rotor 1 at (l, 0, 0) moves along +y at r l.
  const Wrench yaw = rotor_drag_wrench_B(v, one, Eigen::Vector3d::Zero(), {0.0, 0.0, 2.0});
  const Eigen::Vector3d hub(0.0, 2.0 * v.arm_length, 0.0);
  CHECK((yaw.f_B - (-1e-4 * 500 * (hub - a.dot(hub) * a))).norm() < 1e-15);
}

TEST_CASE("environment.wind: the keys and their defaults") {
  const Scenario none = scenario_with("");
  CHECK_FALSE(none.wind.enabled);
  const Scenario s = scenario_with(R"(environment:
  wind:
    mean: [3, 4, 0]
    gusts: [{t: 1.0, duration: 0.5, amplitude: [0, 2, 0]}]
    turbulence: {model: dryden, w20: 7.7}
)");
  REQUIRE(s.wind.enabled);
  CHECK(s.wind.mean == Eigen::Vector3d(3, 4, 0));
  REQUIRE(s.wind.gusts.size() == 1);
  CHECK(s.wind.gusts[0].duration == 0.5);
  REQUIRE(s.wind.turbulence);
  CHECK(s.wind.turbulence->airspeed == 5.0);  // |mean|
  CHECK(s.wind.turbulence->sigma.z() == Approx(0.77));
  CHECK(s.wind.turbulence->length_scale.z() == Approx(3.048));  // the 10 ft floor
  const Scenario given = scenario_with(R"(environment:
  wind:
    turbulence: {model: dryden, sigma: [1, 2, 3], length_scale: [10, 20, 30], airspeed: 7}
)");
  CHECK(given.wind.mean == Eigen::Vector3d::Zero());
  CHECK(given.wind.turbulence->sigma == Eigen::Vector3d(1, 2, 3));
  CHECK(given.wind.turbulence->length_scale == Eigen::Vector3d(10, 20, 30));
  CHECK(given.wind.turbulence->airspeed == 7.0);
  CHECK(scenario_with("environment: {wind: {}}").wind.enabled);
}

TEST_CASE("environment.wind: bad values are located") {
  CHECK_THAT(scenario_error("environment: {wind: {turbulence: {model: karman, w20: 5}}}"),
             Catch::Contains("environment.wind.turbulence.model: unknown turbulence model"));
  CHECK_THAT(scenario_error("environment: {wind: {turbulence: {model: dryden, sigma: [1, 1, 1]}}}"),
             Catch::Contains("missing required key: 'length_scale'"));
  CHECK_THAT(scenario_error("environment: {wind: {turbulence: {model: dryden, sigma: [1, 1, 1], "
                            "length_scale: [1, 1, 1], w20: 3}}}"),
             Catch::Contains("environment.wind.turbulence.w20: not allowed together with sigma"));
  CHECK_THAT(scenario_error("environment: {wind: {turbulence: {model: dryden}}}"),
             Catch::Contains("'w20'"));
  CHECK_THAT(scenario_error("environment: {wind: {turbulence: {model: dryden, w20: 3, "
                            "airspeed: 0}}}"),
             Catch::Contains("environment.wind.turbulence.airspeed: must be > 0"));
}
