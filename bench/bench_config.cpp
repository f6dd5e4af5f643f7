// Loading the paper scenario's YAML (with its vehicle and gains files) into a validated Scenario.
#include <benchmark/benchmark.h>

#include "bench_fixtures.hpp"
#include "tiltsim/config/loader.hpp"

namespace tiltsim::bench {
namespace {

void BM_LoadPaperScenario(benchmark::State& st) {
  const std::string path = source_path("scenarios/paper_pitch18.yaml");
  for (auto _ : st) {
    Scenario scenario = load_scenario(path);
    benchmark::DoNotOptimize(scenario);
  }
}
BENCHMARK(BM_LoadPaperScenario)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tiltsim::bench
