// The wrench allocation with independent tilts (model/wrench_allocation.hpp, docs/control.md §1):
// the minimum-norm solution when no limit binds, the 2-D search when one does, and the fallback
// when no admissible X gives the wrench.
#include <benchmark/benchmark.h>

#include "bench_fixtures.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/wrench_allocation.hpp"

namespace tiltsim::bench {
namespace {

const Vehicle& actuated_vehicle() {
  static const Vehicle v = load_vehicle(source_path("configs/vehicle_actuated.yaml"));
  return v;
}

// The rest wrench at roll 5 deg, pitch 18 deg plus a small attitude torque: what a full-pose
// controller asks in the paper mission's pitch ramp.
Wrench flight_wrench(const Vehicle& v) {
  Wrench w;
  w.f_B = rotation_from_euler({deg_to_rad(5.0), deg_to_rad(18.0), 0.0}).transpose() *
          Eigen::Vector3d(0.0, 0.0, v.mass * v.gravity);
  w.tau_B = {2e-3, -1e-3, 5e-4};
  return w;
}

// No limit binds: X0 = A^+ w, its check, speeds and tilts.
void BM_Allocate(benchmark::State& st) {
  const Vehicle& v = paper_scenario().vehicle;
  const WrenchAllocator allocator(v);
  Wrench w = flight_wrench(v);
  const RotorVector previous = RotorVector::Zero();
  for (auto _ : st) {
    benchmark::DoNotOptimize(w);
    AllocationResult r = allocator.allocate(w, previous);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Allocate);

// The +-45 deg tilt limit binds at pitch 30 deg: the search of the solution plane.
void BM_AllocateConstrained(benchmark::State& st) {
  const Vehicle& v = actuated_vehicle();
  const WrenchAllocator allocator(v);
  Wrench w;
  w.f_B = rotation_from_euler({0.0, deg_to_rad(30.0), 0.0}).transpose() *
          Eigen::Vector3d(0.0, 0.0, v.mass * v.gravity);
  const RotorVector previous = RotorVector::Zero();
  for (auto _ : st) {
    benchmark::DoNotOptimize(w);
    AllocationResult r = allocator.allocate(w, previous);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AllocateConstrained)->Unit(benchmark::kMicrosecond);

// Far too much yaw torque for the +-45 deg tilts: the fallback gives up yaw (bisection).
void BM_AllocateSaturated(benchmark::State& st) {
  const Vehicle& v = actuated_vehicle();
  const WrenchAllocator allocator(v);
  Wrench w = flight_wrench(v);
  w.tau_B[2] = 5.0 * v.mass * v.gravity * v.arm_length;
  const RotorVector previous = RotorVector::Zero();
  for (auto _ : st) {
    benchmark::DoNotOptimize(w);
    AllocationResult r = allocator.allocate(w, previous);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AllocateSaturated)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tiltsim::bench
