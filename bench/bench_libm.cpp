// The libm calls a step is made of, alone: the floor under BM_Step. A step must call these with
// the same arguments to stay bit-identical, so their count times their cost bounds how fast a
// step can be (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>

#include "tiltsim/core/frames.hpp"

namespace tiltsim::bench {
namespace {

// Arguments in the range the simulator sees: angles of a few tenths of a radian.
constexpr double kAngle = 0.3141592653589793;  // [rad] 18 deg

void BM_Libm_SinCos(benchmark::State& st) {
  double x = kAngle;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    const double s = std::sin(x), c = std::cos(x);  // fused into one sincos call by the compiler
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_Libm_SinCos);

void BM_Libm_Atan2(benchmark::State& st) {
  double y = 0.3, x = 0.95;
  for (auto _ : st) {
    benchmark::DoNotOptimize(y);
    benchmark::DoNotOptimize(x);
    const double a = std::atan2(y, x);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Libm_Atan2);

void BM_Libm_Asin(benchmark::State& st) {
  double x = 0.3;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    const double a = std::asin(x);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Libm_Asin);

void BM_Libm_Remainder(benchmark::State& st) {
  double x = kAngle;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    const double a = std::remainder(x, 2.0 * kPi);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Libm_Remainder);

void BM_Libm_Sqrt(benchmark::State& st) {
  double x = 2.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(x);
    const double a = std::sqrt(x);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Libm_Sqrt);

}  // namespace
}  // namespace tiltsim::bench
