// Wrench allocation with independent tilts (docs/control.md §1): the effectiveness matrix against
// hand-derived entries and the rotor wrench, the minimum-norm allocation, the limits, the fallback
// priority, the tilt hold near zero force and lost rotors.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>

#include "test_support.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/wrench_allocation.hpp"

using namespace tiltsim;
using tiltsim::test::kEps;
using tiltsim::test::max_abs_diff;
using tiltsim::test::reference_vehicle;
using tiltsim::test::source_path;
using tiltsim::test::str;

namespace {

// Uniform numbers in [lo, hi) from the raw 64-bit output of mt19937_64 (its sequence is fixed by
// the standard; std distributions are not).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 engine_;
};

// A random wrench of the size a hovering vehicle sees: force up to the weight in each component
// (vertical around the weight), torque up to 0.2 m g l.
Wrench random_wrench(Uniform& u, const Vehicle& v, double scale = 1.0) {
  const double weight = v.mass * v.gravity;
  const double torque = 0.2 * weight * v.arm_length;
  Wrench w;
  w.f_B =
      scale * Eigen::Vector3d(u(-0.5, 0.5) * weight, u(-0.5, 0.5) * weight, u(0.5, 1.5) * weight);
  w.tau_B = scale * Eigen::Vector3d(u(-1, 1) * torque, u(-1, 1) * torque, u(-1, 1) * torque);
  return w;
}

// |a - b| relative to the wrench scale (m g for forces, m g l for torques).
double relative_error(const Vehicle& v, const Wrench& a, const Wrench& b) {
  const double weight = v.mass * v.gravity;
  return std::max((a.f_B - b.f_B).norm() / weight,
                  (a.tau_B - b.tau_B).norm() / (weight * v.arm_length));
}

}  // namespace

TEST_CASE("effectiveness matrix: hand-derived entries for configs/vehicle.yaml", "[wrench_alloc]") {
  const Vehicle v = load_vehicle(source_path("configs/vehicle.yaml"));
  const double l = 0.225;
  const double k = 1.14e-7 / 2.98e-6;  // Km / Kf [m]
  // Columns s1 c1 s2 c2 s3 c3 s4 c4; t1 = (0,1,0), t2 = (-1,0,0), t3 = (0,-1,0), t4 = (1,0,0);
  // torque r_i x F_i + sigma_i k F_i, sigma = (+1, -1, +1, -1). docs/control.md Eq. (C2).
  EffectivenessMatrix expected;
  expected << 0, 0, -1, 0, 0, 0, 1, 0,  // f_x
      1, 0, 0, 0, -1, 0, 0, 0,          // f_y
      0, 1, 0, 1, 0, 1, 0, 1,           // f_z
      0, 0, k, l, 0, 0, -k, -l,         // tau_x
      k, -l, 0, 0, -k, l, 0, 0,         // tau_y
      l, k, l, -k, l, k, l, -k;         // tau_z
  const EffectivenessMatrix A = effectiveness_matrix(v);
  INFO(A);
  CHECK(max_abs_diff(A, expected) <= 2 * kEps);

  // Effectiveness scales each rotor's two columns.
  const RotorVector e(1.0, 0.5, 0.0, 0.25);
  const EffectivenessMatrix Ae = effectiveness_matrix(v, e);
  for (int i = 0; i < kNumRotors; ++i) {
    CHECK(max_abs_diff(Ae.middleCols<2>(sine_index(i)),
                       e[i] * expected.middleCols<2>(sine_index(i))) <= 2 * kEps);
  }
}

TEST_CASE("A X equals the rotor wrench of the speeds and tilts of X", "[wrench_alloc]") {
  const Vehicle v = reference_vehicle();
  const EffectivenessMatrix A = effectiveness_matrix(v);
  Uniform u(12);
  for (int trial = 0; trial < 1000; ++trial) {
    RotorVector speeds, tilts;
    for (int i = 0; i < kNumRotors; ++i) {
      speeds[i] = u(0.0, 1200.0);
      tilts[i] = u(-1.5, 1.5);
    }
    const AllocationVector X = allocation_vector(v, speeds, tilts);
    const Wrench expected = rotor_wrench_B(v, speeds, tilts);
    const Wrench got = to_wrench(A * X);
    const double scale = v.thrust_coefficient * 1200.0 * 1200.0;
    INFO("speeds " << str(speeds) << " tilts " << str(tilts));
    CHECK((got.f_B - expected.f_B).norm() <= 1e-12 * scale);
    CHECK((got.tau_B - expected.tau_B).norm() <= 1e-12 * scale * v.arm_length);
  }
}

TEST_CASE("the minimum-norm allocation gives the wrench, without limits", "[wrench_alloc]") {
  const Vehicle v = reference_vehicle();
  const WrenchAllocator allocator(v);
  CHECK(allocator.null_space_dimension() == 2);
  Uniform u(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Wrench w = random_wrench(u, v);
    const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
    INFO("f_B " << str(w.f_B) << " tau_B " << str(w.tau_B));
    CHECK_FALSE(r.saturated);
    CHECK(relative_error(v, r.achieved_B, w) <= 1e-12);
    const Wrench applied = rotor_wrench_B(v, r.command.rotor_speeds, r.command.tilts);
    CHECK(relative_error(v, applied, w) <= 1e-12);
  }
}

TEST_CASE("level hover: four equal speeds, no tilt", "[wrench_alloc]") {
  const Vehicle v = reference_vehicle();
  const WrenchAllocator allocator(v);
  Wrench w;
  w.f_B = {0.0, 0.0, v.mass * v.gravity};
  const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
  const double hover = std::sqrt(v.mass * v.gravity / (4 * v.thrust_coefficient));
  CHECK(max_abs_diff(r.command.rotor_speeds, RotorVector::Constant(hover)) <= 1e-12 * hover);
  CHECK(r.command.tilts.cwiseAbs().maxCoeff() <= 1e-14);
}

TEST_CASE("zero, huge and non-finite wrenches give no NaN", "[wrench_alloc]") {
  const Vehicle v = reference_vehicle();
  const WrenchAllocator allocator(v);
  const RotorVector previous(0.1, -0.2, 0.3, -0.4);
  const AllocationResult zero = allocator.allocate(Wrench{}, previous);
  CHECK(zero.command.rotor_speeds == RotorVector::Zero());
  CHECK(zero.command.tilts == previous);  // no force: every tilt held
  Wrench huge;
  huge.f_B = {1e300, -1e300, 1e300};
  huge.tau_B = {1e300, 1e300, -1e300};
  CHECK(allocator.allocate(huge, previous).command.rotor_speeds.allFinite());
  CHECK(allocator.allocate(huge, previous).command.tilts.allFinite());
  Wrench nan;
  nan.f_B = {std::nan(""), 0.0, 1.0};
  const AllocationResult r = allocator.allocate(nan, previous);
  CHECK(r.saturated);
  CHECK(r.command.rotor_speeds.allFinite());
  CHECK(r.command.tilts.allFinite());
}
