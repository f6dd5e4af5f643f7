#include "bench_fixtures.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/timeseries.hpp"

namespace tiltsim::bench {
namespace {

// Copies the state and the applied actuators at one instant of a run.
class CaptureSink : public SampleSink {
 public:
  explicit CaptureSink(double t) : t_(t) {}
  void write(const Sample& sample) override {
    if (std::abs(sample.t - t_) < 1e-12) {
      point.t = sample.t;
      point.state = *sample.state;
      point.applied = *sample.applied;
      found = true;
    }
  }
  FlightPoint point;
  bool found = false;

 private:
  double t_;
};

}  // namespace

std::string source_path(const std::string& relative) {
  return std::string(TILTSIM_SOURCE_DIR) + "/" + relative;
}

const Scenario& paper_scenario() {
  static const Scenario scenario = load_scenario(source_path("scenarios/paper_pitch18.yaml"));
  return scenario;
}

const FlightPoint& ramp_flight_point() {
  static const FlightPoint point = [] {
    CaptureSink sink(3.5);
    simulate(paper_scenario(), sink);
    if (!sink.found) throw std::runtime_error("paper mission has no sample at t = 3.5 s");
    return sink.point;
  }();
  return point;
}

const std::vector<CsvRow>& paper_rows() {
  static const std::vector<CsvRow> rows = [] {
    std::FILE* file = std::tmpfile();
    if (file == nullptr) throw std::runtime_error("cannot create a temporary file");
    {
      CsvWriter writer(file, "(temporary)");
      TimeseriesSink sink(writer, true);
      simulate(paper_scenario(), sink);
      writer.flush();
    }
    std::fflush(file);
    const long size = std::ftell(file);
    std::string text(static_cast<std::size_t>(size), '\0');
    std::rewind(file);
    if (std::fread(text.data(), 1, text.size(), file) != text.size()) {
      throw std::runtime_error("cannot read the temporary CSV back");
    }
    std::fclose(file);

    std::vector<CsvRow> parsed;
    const char* p = text.c_str();
    p = std::strchr(p, '\n') + 1;  // skip the header
    while (*p != '\0') {
      CsvRow row{};
      for (std::size_t i = 0; i < kAllColumns; ++i) {
        char* end = nullptr;
        row[i] = std::strtod(p, &end);
        if (end == p) throw std::runtime_error("unexpected CSV text");
        p = end + 1;  // past ',' or '\n'
      }
      parsed.push_back(row);
    }
    return parsed;
  }();
  return rows;
}

}  // namespace tiltsim::bench
