// Construction of the trim feedforward's schedule (trim_schedule.hpp) for an attitude schedule
// that swings at every entry, the hostile-but-valid input of docs/reliability.md ("Cost of hostile
// input"): roll and pitch alternate between about +20 and -20 deg, each entry slightly different
// from the others (as scripts/dev/make_trim_swing.py writes them), so no two attitudes repeat.
// The TrimSchedule is built directly, without the cache. `per_entry` is the cost of one entry.
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_fixtures.hpp"
#include "tiltsim/trim/trim.hpp"
#include "tiltsim/trim/trim_schedule.hpp"

namespace tiltsim::bench {
namespace {

std::vector<AttitudeKey> swinging_keys(long entries) {
  constexpr double kSwingDeg = 20.0;     // [deg] amplitude of roll and pitch
  constexpr double kEntryPeriod = 0.01;  // [s] between entries
  std::vector<AttitudeKey> keys;
  for (long k = 0; k < entries; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const double wobble = static_cast<double>(k * 7919 % 1000) * 0.001;  // [deg]
    const double angle = deg_to_rad(sign * (kSwingDeg - wobble));
    keys.push_back({static_cast<double>(k) * kEntryPeriod, {angle, -angle, 0.0}});
  }
  return keys;
}

void BM_TrimScheduleSwing(benchmark::State& st) {
  const Vehicle& vehicle = paper_scenario().vehicle;
  const std::vector<AttitudeKey> keys = swinging_keys(st.range(0));
  const TrimLimits limits = trim_limits(vehicle);
  std::size_t nodes = 0;
  for (auto _ : st) {
    const TrimSchedule schedule(vehicle, keys, limits);
    nodes = schedule.node_count();
    benchmark::DoNotOptimize(nodes);
  }
  st.counters["nodes"] = static_cast<double>(nodes);
  st.counters["per_entry"] = benchmark::Counter(
      static_cast<double>(keys.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrimScheduleSwing)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tiltsim::bench
