// The output size estimate (output_estimate.hpp) against real runs.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/output_estimate.hpp"
#include "tiltsim/io/timeseries.hpp"
#include "tiltsim/sim/simulation.hpp"

using namespace tiltsim;

namespace {

struct CountingSink : SampleSink {
  long rows = 0;
  void write(const Sample&) override { ++rows; }
};

// Bytes of the CSV a run of `scenario` writes (to an anonymous temporary file).
long csv_bytes(const Scenario& scenario) {
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  long bytes = 0;
  {
    CsvWriter writer(f, "tmpfile");
    TimeseriesSink sink(writer, std::holds_alternative<ClosedLoop>(scenario.control));
    simulate(scenario, sink);
    writer.flush();
    bytes = std::ftell(f);
  }
  std::fclose(f);
  return bytes;
}

}  // namespace

TEST_CASE("the row count of the estimate is exact for every output.every") {
  Scenario s = load_scenario(std::string(TILTSIM_SOURCE_DIR) + "/scenarios/open_loop_climb.yaml");
  s.sim.duration = 0.5;  // 500 steps
  for (long every : {1L, 3L, 7L, 10L, 250L, 499L, 500L, 100000L}) {
    s.output.every = every;
    CountingSink sink;
    simulate(s, sink);
    CHECK(estimate_run_size(s).rows == sink.rows);
    CHECK(estimate_run_size(s).steps == 500);
  }
}

TEST_CASE("the byte estimate is within 25% of the real CSV of a flight that moves") {
  // 16 bytes per value was measured on paper_pitch18 (15.5); roll_hover writes 14.5. A vehicle at
  // rest writes shorter numbers (hover.yaml: 4.5 bytes per value), so the estimate is an upper
  // bound there; the warning is about runs that fill disks, so erring high is the safe side.
  for (const char* name : {"paper_pitch18", "roll_hover"}) {
    const Scenario s =
        load_scenario(std::string(TILTSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const double real = static_cast<double>(csv_bytes(s));
    CHECK(estimate_run_size(s).bytes == Approx(real).epsilon(0.25));
  }
}

TEST_CASE("a long run at 1 kHz is estimated above the 1 GB warning threshold") {
  Scenario s = load_scenario(std::string(TILTSIM_SOURCE_DIR) + "/scenarios/paper_pitch18.yaml");
  s.sim.duration = 3000.0;  // 3 million rows of 27 values
  CHECK(estimate_run_size(s).bytes > kLargeOutputBytes);
  s.output.every = 10;
  CHECK(estimate_run_size(s).bytes < kLargeOutputBytes);
}
