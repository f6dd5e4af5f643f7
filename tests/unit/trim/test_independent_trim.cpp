// Trim with four independent tilts (trim/independent_trim.hpp): the rest equilibrium against the
// rigid-body derivative, the shipped vehicles' figures (docs/trim.md, "Independent tilts"), the
// limits and the nearest attitude.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/model/rigid_body.hpp"
#include "tiltsim/trim/envelope.hpp"
#include "tiltsim/trim/independent_trim.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::source_path;
using tiltsim::test::state_at_rest;

namespace {

Vehicle shipped() { return load_vehicle(source_path("configs/vehicle.yaml")); }
Vehicle actuated() { return load_vehicle(source_path("configs/vehicle_actuated.yaml")); }

// The largest rigid-body acceleration at rest at the trim, relative: |v_dot| / g and
// |J w_dot| / (m g l) (independently of the trim code, docs/model.md Eq. (M8)-(M10)).
double rest_residual(const Vehicle& v, const Trim& t) {
  const State s = state_at_rest({0, 0, 1}, t.attitude);
  const StateDot d = rigid_body_derivative(v, s, t.actuators);
  const Eigen::Vector3d torque = v.inertia.cwiseProduct(d.w_dot);
  return std::max(d.v_dot.norm() / v.gravity, torque.norm() / (v.mass * v.gravity * v.arm_length));
}

}  // namespace

TEST_CASE("independent trims are rest equilibria of the rigid body (residual <= 1e-9)",
          "[independent_trim]") {
  const Vehicle v = shipped();
  for (const auto& [roll, pitch] : {std::pair{0.0, 0.0},
                                    {0.0, 25.0},
                                    {0.0, 45.0},
                                    {30.0, 30.0},
                                    {-20.0, 40.0},
                                    {60.0, 0.0},
                                    {10.0, -70.0}}) {
    INFO("roll " << roll << " pitch " << pitch);
    const TrimResult r = solve_independent_trim(v, euler_deg(roll, pitch, 0.0), trim_limits(v));
    REQUIRE(r.trim);
    CHECK_FALSE(r.trim->unique);
    CHECK(r.trim->relative_residual <= kTrimResidualTolerance);
    CHECK(rest_residual(v, *r.trim) <= 1e-9);
  }
}

TEST_CASE("pitch 25 deg on configs/vehicle.yaml: the minimum-norm equilibrium",
          "[independent_trim]") {
  // The issue's figures, w = (629, 569, 629, 788) rad/s, tilts (22.9, 30.8, 22.9, -51.3) deg, are
  // another point of the same plane of equilibria (|X| = 2.671 N); the minimum-norm one has
  // |X| = 2.503 N: rotors 1 and 3 untilted, their speeds equal (docs/trim.md).
  const Vehicle v = shipped();
  const TrimResult r = solve_independent_trim(v, euler_deg(0.0, 25.0, 0.0), trim_limits(v));
  REQUIRE(r.trim);
  const ActuatorValues& a = r.trim->actuators;
  CHECK(a.rotor_speeds[0] == Approx(590.8227).epsilon(1e-6));
  CHECK(a.rotor_speeds[1] == Approx(662.1692).epsilon(1e-6));
  CHECK(a.rotor_speeds[2] == Approx(590.8227).epsilon(1e-6));
  CHECK(a.rotor_speeds[3] == Approx(720.5360).epsilon(1e-6));
  CHECK(std::abs(rad_to_deg(a.tilts[0])) <= 1e-9);
  CHECK(rad_to_deg(a.tilts[1]) == Approx(47.94224).epsilon(1e-6));
  CHECK(std::abs(rad_to_deg(a.tilts[2])) <= 1e-9);
  CHECK(rad_to_deg(a.tilts[3]) == Approx(-38.83317).epsilon(1e-6));
  // The issue's point balances the same wrench (to its three printed digits).
  const ActuatorValues issue{
      RotorVector(629, 569, 629, 788),
      RotorVector(deg_to_rad(22.9), deg_to_rad(30.8), deg_to_rad(22.9), deg_to_rad(-51.3))};
  CHECK(evaluate_trim(v, euler_deg(0.0, 25.0, 0.0), issue).relative_residual <= 2e-3);
}

TEST_CASE("+-45 deg tilts: pure pitch to 37.77 deg, roll = pitch to 25.10 deg",
          "[independent_trim]") {
  const Vehicle v = actuated();
  const TrimLimits limits = trim_limits(v);
  const TrimResult pitch = solve_independent_trim(v, euler_deg(0.0, 60.0, 0.0), limits);
  REQUIRE(pitch.infeasible);
  CHECK(pitch.infeasible->failure == TrimFailure::kTiltLimit);
  REQUIRE(pitch.infeasible->nearest);
  CHECK(rad_to_deg(pitch.infeasible->nearest->attitude.pitch) == Approx(37.769).margin(1e-3));
  CHECK(pitch.infeasible->nearest->relative_residual <= kTrimResidualTolerance);
  const TrimResult both = solve_independent_trim(v, euler_deg(30.0, 30.0, 0.0), limits);
  REQUIRE(both.infeasible);
  REQUIRE(both.infeasible->nearest);
  CHECK(rad_to_deg(both.infeasible->nearest->attitude.roll) == Approx(25.102).margin(1e-3));
  CHECK(rad_to_deg(both.infeasible->nearest->attitude.pitch) == Approx(25.102).margin(1e-3));
  // Every tilt of the nearest trim within the limits.
  for (int i = 0; i < kNumRotors; ++i) {
    CHECK(std::abs(both.infeasible->nearest->actuators.tilts[i]) <= deg_to_rad(45.0));
    CHECK(both.infeasible->nearest->actuators.rotor_speeds[i] <= 1200.0);
  }
  // Inside: held, within the limits.
  const TrimResult in = solve_independent_trim(v, euler_deg(0.0, 37.0, 0.0), limits);
  REQUIRE(in.trim);
  CHECK(rest_residual(v, *in.trim) <= 1e-9);
}

TEST_CASE("a speed limit below level hover: not even level hover", "[independent_trim]") {
  Vehicle v = shipped();
  v.actuators.max_rotor_speed = 500.0;  // level hover needs 620 rad/s
  const TrimResult r = solve_independent_trim(v, euler_deg(0.0, 10.0, 0.0), trim_limits(v));
  REQUIRE(r.infeasible);
  CHECK(r.infeasible->failure == TrimFailure::kSpeedLimit);
  CHECK_FALSE(r.infeasible->nearest);
}

TEST_CASE("independent envelope contains the paired one", "[independent_trim]") {
  const Vehicle v = actuated();
  EnvelopeGrid grid;
  grid.max_deg = 50.0;
  grid.step_deg = 5.0;
  const auto paired = compute_envelope(v, grid, trim_limits(v), TiltCoupling::kPaired);
  const auto independent = compute_envelope(v, grid, trim_limits(v), TiltCoupling::kIndependent);
  REQUIRE(paired.size() == independent.size());
  int held_paired = 0, held_independent = 0;
  for (std::size_t k = 0; k < paired.size(); ++k) {
    held_paired += paired[k].result.trim ? 1 : 0;
    held_independent += independent[k].result.trim ? 1 : 0;
    if (paired[k].result.trim) CHECK(independent[k].result.trim);
  }
  CHECK(held_independent > 2 * held_paired);
}
