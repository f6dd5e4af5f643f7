// Loads a scenario with tiltsim's library, runs it and prints one line: the number of samples,
// the run's end time and the final position. Built against an installed tiltsim
// (examples/consumer/CMakeLists.txt: find_package(tiltsim 0.2 REQUIRED), tiltsim::core).
//   consumer SCENARIO.yaml
#include <cstdio>
#include <exception>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/version.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace {

// Counts the samples simulate() writes and keeps the last position.
class CountingSink : public tiltsim::SampleSink {
 public:
  void write(const tiltsim::Sample& sample) override {
    ++rows;
    p_WB = sample.state->p_WB;
  }
  long rows = 0;
  Eigen::Vector3d p_WB{0, 0, 0};  // [m] position of the last sample, in W
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml\n", argv[0]);
    return 2;
  }
  try {
    const tiltsim::Scenario scenario = tiltsim::load_scenario(argv[1]);
    CountingSink sink;
    const tiltsim::RunResult result = tiltsim::simulate(scenario, sink);
    std::printf(
        "consumer: tiltsim %s: %ld rows to t = %.3f s, final p_WB = [%.4f, %.4f, %.4f] m%s\n",
        tiltsim::kVersion, sink.rows, result.t_end, sink.p_WB.x(), sink.p_WB.y(), sink.p_WB.z(),
        result.failure ? " (the run failed)" : "");
    return result.failure ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
