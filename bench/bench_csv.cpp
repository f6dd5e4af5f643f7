// One CSV row through the buffered writer (shortest round-trip numbers, 64 KiB buffer, fwrite to
// /dev/null), cycling through the real rows of the paper mission: the 21 pinned columns, and the
// 27 of a closed-loop run. Reported as rows per second (items_per_second).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <stdexcept>

#include "bench_fixtures.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/timeseries.hpp"

namespace tiltsim::bench {
namespace {

void BM_CsvRow(benchmark::State& st) {
  const std::size_t columns = static_cast<std::size_t>(st.range(0));
  const std::vector<CsvRow>& rows = paper_rows();
  std::FILE* null_file = std::fopen("/dev/null", "wb");
  if (null_file == nullptr) throw std::runtime_error("cannot open /dev/null");
  {
    CsvWriter writer(null_file, "/dev/null");
    std::size_t i = 0;
    for (auto _ : st) {
      writer.row(rows[i].data(), columns);
      if (++i == rows.size()) i = 0;
    }
    writer.flush();
  }
  std::fclose(null_file);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_CsvRow)->Arg(kPinnedColumns)->Arg(kAllColumns);

// The whole paper mission with every step written through the real sink to /dev/null: the
// in-process part of `tiltsim run scenarios/paper_pitch18.yaml` (no YAML, no process start).
void BM_PaperMissionToCsv(benchmark::State& st) {
  const Scenario& scenario = paper_scenario();
  std::FILE* null_file = std::fopen("/dev/null", "wb");
  if (null_file == nullptr) throw std::runtime_error("cannot open /dev/null");
  for (auto _ : st) {
    CsvWriter writer(null_file, "/dev/null");
    TimeseriesSink sink(writer, true);
    RunResult result = simulate(scenario, sink);
    writer.flush();
    benchmark::DoNotOptimize(result);
  }
  std::fclose(null_file);
}
BENCHMARK(BM_PaperMissionToCsv)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tiltsim::bench
