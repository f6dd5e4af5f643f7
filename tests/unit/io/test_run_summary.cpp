// The run summary record (run_summary.hpp): fixed fields in all three formats.
#include <catch2/catch.hpp>

#include "tiltsim/io/run_summary.hpp"

namespace {

tiltsim::RunResult closed_loop_result() {
  tiltsim::RunResult r;
  r.steps_completed = 100;
  r.t_end = 0.1;
  r.metrics.has_reference = true;
  r.metrics.final_position_error = 0.25;
  r.metrics.rms_position_error = 0.125;
  r.metrics.settling = {0.05, 1.0, 0.02};
  r.metrics.settling_time = 0.03;
  r.metrics.max_rotor_speed = 650.5;
  return r;
}

tiltsim::Scenario scenario_named(const std::string& name) {
  tiltsim::Scenario s;
  s.name = name;
  s.sim.dt = 0.001;
  s.sim.duration = 0.1;
  return s;
}

}  // namespace

TEST_CASE("summary format follows the file extension") {
  CHECK(tiltsim::summary_format_for_path("a/run.yaml") == tiltsim::SummaryFormat::kYaml);
  CHECK(tiltsim::summary_format_for_path("run.yml") == tiltsim::SummaryFormat::kYaml);
  CHECK(tiltsim::summary_format_for_path("run.json") == tiltsim::SummaryFormat::kJson);
  CHECK(tiltsim::summary_format_for_path("run.summary.csv") == tiltsim::SummaryFormat::kCsv);
  CHECK_FALSE(tiltsim::summary_format_for_path("run.txt").has_value());
  CHECK_FALSE(tiltsim::summary_format_for_path("run").has_value());
}

TEST_CASE("the same fields in the same order, whatever the run") {
  const auto closed = tiltsim::run_summary_fields(scenario_named("a"), closed_loop_result(), 1.5);
  tiltsim::RunResult open;
  open.failure = tiltsim::RunFailure{0.5, "vz", 0.0, "", 0.0};
  const auto failed = tiltsim::run_summary_fields(scenario_named("b"), open, 0.0);
  const std::vector<std::string> columns = tiltsim::run_summary_columns();
  REQUIRE(closed.size() == columns.size());
  REQUIRE(failed.size() == columns.size());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    CHECK(closed[i].key == columns[i]);
    CHECK(failed[i].key == columns[i]);
  }
  CHECK(columns.front() == "scenario");
  CHECK(columns.back() == "wall_time_s");
}

TEST_CASE("YAML, JSON and CSV renderings of a closed-loop and a failed open-loop run") {
  const auto fields =
      tiltsim::run_summary_fields(scenario_named("paper"), closed_loop_result(), 1.5);
  const std::string yaml = tiltsim::format_run_summary(fields, tiltsim::SummaryFormat::kYaml);
  CHECK(yaml.find("scenario: \"paper\"\n") != std::string::npos);
  CHECK(yaml.find("rms_position_error_m: 0.125\n") != std::string::npos);
  CHECK(yaml.find("settling_time_s: 0.03\n") != std::string::npos);
  CHECK(yaml.find("diverged: false\ndiverged_t_s: null\n") != std::string::npos);
  CHECK(yaml.find("rotor_speed_max_rad_s: null\n") != std::string::npos);  // no upper limit
  const std::string json = tiltsim::format_run_summary(fields, tiltsim::SummaryFormat::kJson);
  CHECK(json.rfind("{\n  \"scenario\": \"paper\",\n", 0) == 0);
  CHECK(json.find("  \"wall_time_s\": 1.5\n}\n") != std::string::npos);

  tiltsim::RunResult failed;
  failed.failure = tiltsim::RunFailure{0.5, "v\"z", 0.0, "", 0.0};
  const auto f = tiltsim::run_summary_fields(scenario_named("a,b"), failed, 0.25);
  const std::string csv = tiltsim::format_run_summary(f, tiltsim::SummaryFormat::kCsv);
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string row = csv.substr(csv.find('\n') + 1);
  CHECK(header.rfind("scenario,control,integrator,", 0) == 0);
  CHECK(row.rfind("\"a,b\",open_loop,euler,0.001,0.1,0,0,true,0.5,\"v\"\"z\",,,", 0) == 0);
  CHECK(row.size() > 0);
  CHECK(row.back() == '\n');
  CHECK(std::count(row.begin(), row.end(), '\n') == 1);
  const std::string fjson = tiltsim::format_run_summary(f, tiltsim::SummaryFormat::kJson);
  CHECK(fjson.find("\"diverged_variable\": \"v\\\"z\"") != std::string::npos);
  CHECK(fjson.find("\"final_position_error_m\": null") != std::string::npos);
}

TEST_CASE("input_hash: in every summary, null unless the caller gives it") {
  const auto without = tiltsim::run_summary_fields(scenario_named("a"), closed_loop_result(), 1.5);
  const auto with = tiltsim::run_summary_fields(scenario_named("a"), closed_loop_result(), 1.5,
                                                "0123456789abcdef");
  const std::string yaml_without =
      tiltsim::format_run_summary(without, tiltsim::SummaryFormat::kYaml);
  const std::string yaml_with = tiltsim::format_run_summary(with, tiltsim::SummaryFormat::kYaml);
  CHECK(yaml_without.find("\ninput_hash: null\n") != std::string::npos);
  CHECK(yaml_with.find("\ninput_hash: \"0123456789abcdef\"\n") != std::string::npos);
  const std::string csv = tiltsim::format_run_summary(with, tiltsim::SummaryFormat::kCsv);
  CHECK(csv.find(",diverged_variable,input_hash,") != std::string::npos);
  CHECK(csv.find(",0123456789abcdef,") != std::string::npos);
}
