// Wrench allocation with independent tilts (docs/control.md §1): the effectiveness matrix against
// hand-derived entries and the rotor wrench, the minimum-norm allocation, the limits, the fallback
// priority, the tilt hold near zero force and lost rotors.
#include <Eigen/QR>
#include <Eigen/SVD>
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

namespace {

Vehicle actuated_vehicle() { return load_vehicle(source_path("configs/vehicle_actuated.yaml")); }

// Every rotor's command within the vehicle's limits, exactly.
void check_within_limits(const Vehicle& v, const ActuatorValues& c) {
  for (int i = 0; i < kNumRotors; ++i) {
    CHECK(std::isfinite(c.rotor_speeds[i]));
    CHECK(std::isfinite(c.tilts[i]));
    CHECK(c.rotor_speeds[i] >= v.actuators.min_rotor_speed);
    CHECK(c.rotor_speeds[i] <= v.actuators.max_rotor_speed);
    CHECK(c.tilts[i] >= v.actuators.min_tilt);
    CHECK(c.tilts[i] <= v.actuators.max_tilt);
  }
}

// X of a command, admissible for `v`'s limits to `tol` [N].
bool admissible_x(const Vehicle& v, const AllocationVector& X, double tol) {
  const double force_max =
      v.thrust_coefficient * v.actuators.max_rotor_speed * v.actuators.max_rotor_speed;
  for (int i = 0; i < kNumRotors; ++i) {
    const double s = X[sine_index(i)], c = X[cosine_index(i)];
    if (std::hypot(s, c) > force_max + tol) return false;
    if (s > std::tan(v.actuators.max_tilt) * c + tol) return false;
    if (s < std::tan(v.actuators.min_tilt) * c - tol) return false;
    if (c < -tol) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("limits are never exceeded; a feasible wrench is met exactly", "[wrench_alloc]") {
  const Vehicle v = actuated_vehicle();
  const WrenchAllocator allocator(v);
  const EffectivenessMatrix A = effectiveness_matrix(v);
  const Eigen::Matrix<double, 8, 6> A_pinv = A.completeOrthogonalDecomposition().pseudoInverse();
  Uniform u(2026);
  int saturated = 0, constrained = 0;
  const int trials = 3000;
  for (int trial = 0; trial < trials; ++trial) {
    const double scale = trial % 3 == 0 ? 2.5 : 1.0;
    const Wrench w = random_wrench(u, v, scale);
    const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
    INFO("f_B " << str(w.f_B) << " tau_B " << str(w.tau_B));
    check_within_limits(v, r.command);
    const Wrench applied = rotor_wrench_B(v, r.command.rotor_speeds, r.command.tilts);
    CHECK(relative_error(v, applied, r.achieved_B) <= 1e-12);
    if (r.saturated) {
      ++saturated;
      continue;
    }
    CHECK(relative_error(v, r.achieved_B, w) <= 1e-12);
    // Where the minimum-norm X breaks a limit, the search found another point of the plane.
    if (!admissible_x(v, A_pinv * to_vector(w), 0.0)) ++constrained;
  }
  INFO(saturated << " saturated, " << constrained << " constrained of " << trials);
  CHECK(saturated > trials / 20);
  CHECK(constrained > trials / 20);
}

TEST_CASE("the constrained solution is the admissible point of the plane nearest X0",
          "[wrench_alloc]") {
  // Brute force: admissible points sampled densely around the solution are never nearer X0.
  const Vehicle v = actuated_vehicle();
  const WrenchAllocator allocator(v);
  const EffectivenessMatrix A = effectiveness_matrix(v);
  const Eigen::Matrix<double, 8, 6> A_pinv = A.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::JacobiSVD<EffectivenessMatrix> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 8, 2> N = svd.matrixV().rightCols<2>();
  Uniform u(99);
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 40; ++trial) {
    const Wrench w = random_wrench(u, v);
    const AllocationVector X0 = A_pinv * to_vector(w);
    if (admissible_x(v, X0, 0.0)) continue;
    const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
    if (r.saturated) continue;
    ++checked;
    const AllocationVector X = allocation_vector(v, r.command.rotor_speeds, r.command.tilts);
    const double best = (X - X0).norm();
    const Eigen::Vector2d z_star = N.transpose() * (X - X0);
    INFO("f_B " << str(w.f_B) << " tau_B " << str(w.tau_B) << " |X - X0| " << best);
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector2d z = z_star + best * Eigen::Vector2d(u(-1, 1), u(-1, 1));
      const AllocationVector Y = X0 + N * z;
      if (admissible_x(v, Y, 0.0)) CHECK(z.norm() >= best * (1.0 - 1e-9));
    }
  }
  CHECK(checked >= 20);
}

TEST_CASE("fallback: too much yaw torque gives up yaw, keeps force and roll/pitch torque",
          "[wrench_alloc]") {
  const Vehicle v = actuated_vehicle();
  const WrenchAllocator allocator(v);
  const double weight = v.mass * v.gravity;
  Wrench w;
  w.f_B = {0.1 * weight, -0.05 * weight, weight};
  w.tau_B = {0.02 * weight * v.arm_length, -0.03 * weight * v.arm_length,
             5.0 * weight * v.arm_length};
  const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
  CHECK(r.saturated);
  check_within_limits(v, r.command);
  const double l = v.arm_length;
  CHECK((r.achieved_B.f_B - w.f_B).norm() <= 1e-12 * weight);
  CHECK(std::abs(r.achieved_B.tau_B[0] - w.tau_B[0]) <= 1e-12 * weight * l);
  CHECK(std::abs(r.achieved_B.tau_B[1] - w.tau_B[1]) <= 1e-12 * weight * l);
  // The yaw torque is the largest one admissible (to the bisection's 2^-40 of the request):
  // positive, well short of the request, and a little more is not admissible.
  CHECK(r.achieved_B.tau_B[2] > 0.0);
  CHECK(r.achieved_B.tau_B[2] < 0.5 * w.tau_B[2]);
  Wrench more = r.achieved_B;
  more.tau_B[2] *= 1.0 + 1e-6;
  CHECK(allocator.allocate(more, RotorVector::Zero()).saturated);
}

TEST_CASE("fallback: a force beyond the rotors' reach keeps attitude torque at zero",
          "[wrench_alloc]") {
  const Vehicle v = actuated_vehicle();
  const WrenchAllocator allocator(v);
  const double weight = v.mass * v.gravity;
  const double force_max = v.thrust_coefficient * 1200.0 * 1200.0;
  Wrench w;
  w.f_B = {0.0, 0.0, 10.0 * force_max};  // ten rotors' worth
  const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
  CHECK(r.saturated);
  check_within_limits(v, r.command);
  CHECK(r.achieved_B.tau_B.norm() <= 1e-12 * weight * v.arm_length);
  CHECK(std::abs(r.achieved_B.f_B[2] - 4.0 * force_max) <= 1e-9 * force_max);
  // A downward force cannot be made at all (c_i >= 0): zero force, no NaN.
  w.f_B = {0.0, 0.0, -weight};
  const AllocationResult down = allocator.allocate(w, RotorVector::Zero());
  // (The bisection stops where the downward force is below the limits' tolerance, 1e-13 m g.)
  CHECK(down.saturated);
  CHECK(down.command.rotor_speeds.maxCoeff() <= 1e-3);
  CHECK(down.achieved_B.f_B.norm() <= 1e-12 * weight);
}

TEST_CASE("a rotor at zero force holds its previous tilt", "[wrench_alloc]") {
  // A minimum-norm X lies in the row space of A: X = A^T y. Choose y so that rotor 1's (s, c)
  // vanish and the other rotors point upwards; then allocate A X.
  const Vehicle v = reference_vehicle();
  const WrenchAllocator allocator(v);
  const EffectivenessMatrix A = allocator.effectiveness();
  const Eigen::Matrix<double, 6, 2> B = A.leftCols<2>();  // rotor 1's columns
  const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 6>> svd(B.transpose(), Eigen::ComputeFullV);
  const Eigen::Matrix<double, 6, 4> Y = svd.matrixV().rightCols<4>();  // B^T y = 0
  Uniform u(5);
  int checked = 0;
  for (int trial = 0; trial < 2000 && checked < 10; ++trial) {
    const Eigen::Vector4d a(u(-1, 1), u(-1, 1), u(-1, 1), u(-1, 1));
    const AllocationVector X = A.transpose() * (Y * a);
    if (X[cosine_index(1)] < 0.1 || X[cosine_index(2)] < 0.1 || X[cosine_index(3)] < 0.1) continue;
    ++checked;
    const RotorVector previous(0.3, -0.2, 0.1, 0.4);
    const Wrench w = to_wrench(A * X);
    const AllocationResult r = allocator.allocate(w, previous);
    CHECK(r.command.tilts[0] == previous[0]);
    CHECK(r.command.rotor_speeds[0] <= 1e-3);  // |X_1| ~ rounding: w_1 = sqrt(|X_1| / Kf)
    CHECK_FALSE(r.saturated);
    CHECK(relative_error(v, r.achieved_B, w) <= 1e-12);
  }
  CHECK(checked == 10);
}

TEST_CASE("a lost rotor: no null space, speed 0, tilt held", "[wrench_alloc]") {
  const Vehicle v = reference_vehicle();
  const WrenchAllocator allocator(v, RotorVector(1.0, 1.0, 1.0, 0.0));
  CHECK(allocator.null_space_dimension() == 0);
  const RotorVector previous(0.0, 0.0, 0.0, 0.25);
  Wrench hover;
  hover.f_B = {0.0, 0.0, v.mass * v.gravity};
  const AllocationResult r = allocator.allocate(hover, previous);
  CHECK(r.command.rotor_speeds[3] == 0.0);
  CHECK(r.command.tilts[3] == previous[3]);
  // Without rotor 4, f_x = 0 and tau_x = 0 switch rotor 2 off too; rotors 1 and 3 carry the
  // weight, tilted to balance their reaction torques: theta = -atan(Km / (Kf l)).
  CHECK_FALSE(r.saturated);
  CHECK(relative_error(v, r.achieved_B, hover) <= 1e-12);
  const double k = v.torque_coefficient / v.thrust_coefficient;
  CHECK(std::abs(r.command.tilts[0] + std::atan(k / v.arm_length)) <= 1e-12);
  CHECK(std::abs(r.command.tilts[2] + std::atan(k / v.arm_length)) <= 1e-12);
  CHECK(r.command.rotor_speeds[1] <= 1e-3);

  // A partly effective rotor keeps the plane of solutions.
  const WrenchAllocator weak(v, RotorVector(0.5, 1.0, 1.0, 1.0));
  CHECK(weak.null_space_dimension() == 2);
  const AllocationResult rw = weak.allocate(hover, previous);
  CHECK(relative_error(v, rw.achieved_B, hover) <= 1e-12);
}

TEST_CASE("no NaN for random inputs on both vehicles and with lost rotors", "[wrench_alloc]") {
  Uniform u(31);
  for (const Vehicle& v : {reference_vehicle(), actuated_vehicle()}) {
    for (const RotorVector& e : {RotorVector(1, 1, 1, 1), RotorVector(0, 1, 1, 1),
                                 RotorVector(1, 0, 0, 1), RotorVector(0.3, 1, 0.7, 1)}) {
      const WrenchAllocator allocator(v, e);
      for (int trial = 0; trial < 200; ++trial) {
        const double scale = std::pow(10.0, u(-6, 6));
        const Wrench w = random_wrench(u, v, scale);
        const AllocationResult r = allocator.allocate(w, RotorVector::Zero());
        CHECK(r.command.rotor_speeds.allFinite());
        CHECK(r.command.tilts.allFinite());
        CHECK(to_vector(r.achieved_B).allFinite());
        for (int i = 0; i < kNumRotors; ++i) {
          if (e[i] == 0.0) CHECK(r.command.rotor_speeds[i] == 0.0);
        }
      }
    }
  }
}
