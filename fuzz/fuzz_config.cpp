// libFuzzer harness: arbitrary bytes through the configuration loaders and validation, as if they
// were a file in scenarios/ (so "vehicle: ../configs/vehicle.yaml" resolves as in the shipped
// scenarios). Bad input must end in InputError and nothing else: any other exception, a crash, a
// sanitizer report, a leak or a hang is a bug. A valid scenario of at most kMaxSteps steps is also
// simulated, its rows formatted as CSV, so the values the loader lets through are exercised.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/output_estimate.hpp"
#include "tiltsim/io/timeseries.hpp"
#include "tiltsim/sim/divergence.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace {

constexpr long kMaxSteps = 2000;  // keeps one input well under the fuzzer's per-input timeout

const std::string& virtual_path() {
  static const std::string path = std::string(TILTSIM_SOURCE_DIR) + "/scenarios/fuzz_input.yaml";
  return path;
}

void simulate_briefly(const tiltsim::Scenario& scenario) {
  const tiltsim::RunSize size = tiltsim::estimate_run_size(scenario);
  if (size.steps > kMaxSteps) return;
  static std::FILE* const null_file = std::fopen("/dev/null", "wb");
  tiltsim::CsvWriter writer(null_file, "/dev/null");
  tiltsim::TimeseriesSink sink(writer,
                               std::holds_alternative<tiltsim::ClosedLoop>(scenario.control));
  const tiltsim::RunResult result = tiltsim::simulate(scenario, sink);
  writer.flush();
  if (result.failure) (void)tiltsim::describe(*result.failure);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    if (tiltsim::validate_config_text(text, virtual_path()) == tiltsim::ConfigKind::kScenario) {
      simulate_briefly(tiltsim::load_scenario_text(text, virtual_path()));
    }
  } catch (const tiltsim::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
