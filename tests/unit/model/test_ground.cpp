// Ground contact (ground.hpp, sim.ground).
#include <catch2/catch.hpp>
#include <cmath>

#include "model_test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/core/frames.hpp"

using namespace tiltsim;
using tiltsim::testing::open_loop_scenario;
using tiltsim::testing::reference_vehicle;
using tiltsim::testing::run;
using tiltsim::testing::source_path;

TEST_CASE("a vehicle resting on the ground with too little thrust stays exactly at rest",
          "[ground]") {
  const Vehicle v = reference_vehicle();
  ActuatorValues u = theorem_hover(v, EulerAngles{});
  u.rotor_speeds *= 0.9;  // 81 % of the weight
  for (Integrator integrator : {Integrator::kEuler, Integrator::kRk4}) {
    Scenario s = open_loop_scenario(v, u, 1e-3, 2.0, integrator);
    s.sim.ground = true;
    s.initial.p_WB = {0.3, -0.2, 0.0};
    s.initial.q_WB = quaternion_from_euler({0.05, -0.03, 0.4});
    for (const auto& r : run(s)) {
      CHECK(r.state.p_WB == Eigen::Vector3d(0.3, -0.2, 0.0));  // no sinking, no sliding
      CHECK(r.state.v_WB.isZero(0.0));
      CHECK(r.state.q_WB.coeffs() == s.initial.q_WB.coeffs());  // no tipping
    }
  }
}

TEST_CASE("a dropped vehicle lands without bounce at t = sqrt(2 h / g)", "[ground]") {
  const Vehicle v = reference_vehicle();
  const double h = 0.5, dt = 1e-3;
  Scenario s = open_loop_scenario(v, ActuatorValues{}, dt, 1.0, Integrator::kRk4);
  s.sim.ground = true;
  s.initial.p_WB = {0.0, 0.0, h};
  s.initial.v_WB = {0.4, 0.0, 0.0};  // drifting sideways
  const auto samples = run(s);
  double t_touch = -1.0;
  for (const auto& r : samples) {
    CHECK(r.state.p_WB.z() >= 0.0);
    if (t_touch < 0.0 && r.state.p_WB.z() == 0.0) t_touch = r.t;
    if (t_touch >= 0.0) {
      CHECK(r.state.p_WB.z() == 0.0);  // stays down: no bounce
      CHECK(r.state.v_WB.isZero(0.0));
    }
  }
  // The first sample on the ground is the first step that ends below it: within one step after
  // the exact touchdown time.
  const double t_exact = std::sqrt(2.0 * h / v.gravity);
  CHECK(t_touch >= t_exact);
  CHECK(t_touch < t_exact + dt);
  // It stopped where it touched: x = 0.4 t at the start of the touchdown step.
  CHECK(samples.back().state.p_WB.x() == Approx(0.4 * (t_touch - dt)).margin(1e-12));
}

TEST_CASE("enough thrust lifts the vehicle off the ground as if there were none", "[ground]") {
  const Vehicle v = reference_vehicle();
  ActuatorValues u = theorem_hover(v, EulerAngles{});
  u.rotor_speeds *= 1.05;
  Scenario s = open_loop_scenario(v, u, 1e-3, 1.0, Integrator::kEuler);
  s.sim.ground = true;
  const auto with_ground = run(s);
  s.sim.ground = false;
  const auto without = run(s);
  REQUIRE(with_ground.size() == without.size());
  for (std::size_t i = 0; i < without.size(); ++i) {
    CHECK(with_ground[i].state.p_WB == without[i].state.p_WB);
    CHECK(with_ground[i].state.v_WB == without[i].state.v_WB);
  }
  CHECK(without.back().state.p_WB.z() > 0.1);
}

TEST_CASE("free flight above the ground is bit-for-bit that of sim.ground: false", "[ground]") {
  for (const char* name : {"scenarios/hover.yaml", "scenarios/roll_hover.yaml",
                           "scenarios/open_loop_climb.yaml", "scenarios/paper_pitch18.yaml"}) {
    Scenario s = load_scenario(source_path(name));
    REQUIRE(s.sim.ground);  // the default
    const auto with_ground = run(s);
    s.sim.ground = false;
    const auto without = run(s);
    REQUIRE(with_ground.size() == without.size());
    bool identical = true;
    for (std::size_t i = 0; i < without.size(); ++i) {
      const State& a = with_ground[i].state;
      const State& b = without[i].state;
      identical = identical && a.p_WB == b.p_WB && a.v_WB == b.v_WB &&
                  a.q_WB.coeffs() == b.q_WB.coeffs() && a.w_WB_B == b.w_WB_B;
    }
    INFO(name);
    CHECK(identical);
  }
}

TEST_CASE("with a motor lag the paper vehicle waits on the ground while its rotors spin up",
          "[ground]") {
  Scenario s = load_scenario(source_path("scenarios/paper_pitch18.yaml"));
  s.vehicle.actuators.motor_time_constant = 0.05;
  s.sim.duration = 1.5;
  const auto samples = run(s);
  const double weight = s.vehicle.mass * s.vehicle.gravity;
  double t_lift = -1.0;
  for (const auto& r : samples) {
    const double thrust =
        s.vehicle.thrust_coefficient * r.state.actuators.rotor_speeds.squaredNorm();
    if (t_lift < 0.0 && r.state.p_WB.z() > 0.0) t_lift = r.t;
    if (t_lift < 0.0) {
      CHECK(r.state.p_WB.z() == 0.0);
      CHECK(thrust <= weight * (1.0 + 1e-2));  // level: vertical thrust = sum Kf w^2
    }
  }
  INFO("lift-off at t = " << t_lift << " s");
  // Spinning up from 0 with tau = 0.05 s, thrust ~ (1 - exp(-t/tau))^2 reaches the weight only
  // after several tau.
  CHECK(t_lift > 0.1);
  CHECK(samples.back().state.p_WB.z() > 0.1);
}
