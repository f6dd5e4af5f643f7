// CSV output: shortest round-trip numbers, the sign of zero, the pinned column order, the rows the
// time-series sink writes, and the output file that appears only when complete.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/output_file.hpp"
#include "tiltsim/io/timeseries.hpp"

using namespace tiltsim;
using tiltsim::test::euler_deg;
using tiltsim::test::read_text_file;
using tiltsim::test::TempDir;

namespace {

// Everything written to a temporary FILE* through `write(writer)`, after the writer's flush().
template <class Fn>
std::string written_by(const Fn& write) {
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  {
    CsvWriter writer(f, "tmpfile");
    write(writer);
    writer.flush();
  }
  std::fflush(f);
  std::rewind(f);
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  return text;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t next; (next = s.find(sep, at)) != std::string::npos; at = next + 1) {
    out.push_back(s.substr(at, next - at));
  }
  out.push_back(s.substr(at));
  return out;
}

// Bitwise equality (distinguishes -0 from 0; NaN never equal).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const std::string kPinnedHeader =
    "t,x,y,z,vx,vy,vz,roll_deg,pitch_deg,yaw_deg,p,q,r,w1,w2,w3,w4,tilt1_deg,tilt2_deg,tilt3_deg,"
    "tilt4_deg";
const std::string kReferenceHeader = ",x_ref,y_ref,z_ref,roll_ref_deg,pitch_ref_deg,yaw_ref_deg";

}  // namespace

TEST_CASE("CSV numbers round-trip exactly through strtod", "[csv]") {
  const std::vector<double> values = {0.1,
                                      1.0 / 3.0,
                                      1e-300,
                                      6.02e23,
                                      0.1 + 0.2,
                                      -2.5,
                                      620.6107621696593,
                                      std::nextafter(1.0, 2.0),
                                      std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::min(),
                                      123456789012345678.0,
                                      -1e-7};
  const std::string text = written_by([&](CsvWriter& w) { w.row(values.data(), values.size()); });
  REQUIRE(text.back() == '\n');
  const std::vector<std::string> fields = split(text.substr(0, text.size() - 1), ',');
  REQUIRE(fields.size() == values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    INFO("field '" << fields[i] << "'");
    char* end = nullptr;
    const double back = std::strtod(fields[i].c_str(), &end);
    CHECK(*end == '\0');
    CHECK(same_bits(back, values[i]));
  }
}

TEST_CASE("CSV numbers are in shortest form", "[csv]") {
  const double values[] = {0.1, 1.0, 0.0, 6.02e23, 1e-300, 0.1 * 3, 12.0};
  const std::string text = written_by([&](CsvWriter& w) { w.row(values, 7); });
  // 0.1 * 3 is not the double nearest 0.3: the shortest string that round-trips shows it in full.
  CHECK(text == "0.1,1,0,6.02e+23,1e-300,0.30000000000000004,12\n");
}

TEST_CASE("negative zero is written as 0", "[csv]") {
  const double values[] = {-0.0, 0.0, -0.0 * 5.0};
  CHECK(written_by([&](CsvWriter& w) { w.row(values, 3); }) == "0,0,0\n");
}

TEST_CASE("the header is the pinned columns in order, then the reference columns", "[csv]") {
  CHECK(written_by([](CsvWriter& w) { w.header(timeseries_columns(false)); }) ==
        kPinnedHeader + "\n");
  CHECK(written_by([](CsvWriter& w) { w.header(timeseries_columns(true)); }) ==
        kPinnedHeader + kReferenceHeader + "\n");
}

TEST_CASE("many rows are buffered and all reach the file", "[csv]") {
  // More than the writer's flush threshold, so the intermediate flushes are exercised too.
  const int n = 20000;
  const std::string text = written_by([&](CsvWriter& w) {
    for (int i = 0; i < n; ++i) {
      const double v[2] = {static_cast<double>(i), 0.5 * i};
      w.row(v, 2);
    }
  });
  const std::vector<std::string> lines = split(text, '\n');
  REQUIRE(lines.size() == static_cast<std::size_t>(n) + 1);  // the last split is after the final \n
  CHECK(lines[0] == "0,0");
  CHECK(lines[12345] == "12345,6172.5");
  CHECK(lines[n - 1] == "19999,9999.5");
  CHECK(lines[n].empty());
}

TEST_CASE("a time-series row holds the state in SI, angles in degrees, yaw wrapped", "[csv]") {
  State s;
  s.p_WB = {1.5, -2.0, 3.25};
  s.v_WB = {0.5, 0.25, -1.0};
  s.q_WB = quaternion_from_euler(euler_deg(10, -20, 30));
  s.w_WB_B = {0.1, 0.2, 0.3};
  ActuatorValues u;
  u.rotor_speeds = {600, 610, 620, 630};
  u.tilts = {deg_to_rad(36), 0, deg_to_rad(-36), 0};
  ReferenceSample r;
  r.p = {6.5, 0.3, 1.0};
  r.attitude = {0.0, deg_to_rad(18), deg_to_rad(190)};  // 190 deg is written as -170

  const std::string text = written_by([&](CsvWriter& w) {
    TimeseriesSink sink(w, true);
    sink.write({0.25, &s, &u, &r});
  });
  const std::vector<std::string> lines = split(text, '\n');
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == kPinnedHeader + kReferenceHeader);
  const std::vector<std::string> f = split(lines[1], ',');
  REQUIRE(f.size() == 27);
  auto num = [&](std::size_t i) { return std::strtod(f[i].c_str(), nullptr); };
  CHECK(f[0] == "0.25");
  CHECK(f[1] == "1.5");
  CHECK(f[3] == "3.25");
  CHECK(f[6] == "-1");
  // Degrees through the quaternion round trip: ~1e-15 rad, i.e. ~1e-13 deg.
  CHECK(num(7) == Approx(10.0).margin(1e-12));
  CHECK(num(8) == Approx(-20.0).margin(1e-12));
  CHECK(num(9) == Approx(30.0).margin(1e-12));
  CHECK(f[10] == "0.1");
  CHECK(f[12] == "0.3");
  CHECK(f[13] == "600");
  CHECK(f[16] == "630");
  CHECK(num(17) == Approx(36.0).margin(1e-12));
  CHECK(f[18] == "0");
  CHECK(num(19) == Approx(-36.0).margin(1e-12));
  CHECK(f[21] == "6.5");
  CHECK(f[23] == "1");
  CHECK(f[24] == "0");
  CHECK(num(25) == Approx(18.0).margin(1e-12));
  CHECK(num(26) == Approx(-170.0).margin(1e-12));
}

TEST_CASE("an open-loop time series has only the pinned columns", "[csv]") {
  const State s;
  const ActuatorValues u;
  const std::string text = written_by([&](CsvWriter& w) {
    TimeseriesSink sink(w, false);
    sink.write({0.0, &s, &u, nullptr});
  });
  const std::vector<std::string> lines = split(text, '\n');
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == kPinnedHeader);
  CHECK(lines[1] == "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0");  // -0 pitch shown as 0
}

TEST_CASE("an output file appears under its name only when committed", "[csv][output]") {
  TempDir dir;
  const std::string path = (dir.path() / "out.csv").string();
  {
    OutputFile file(path);
    std::fputs("partial\n", file.get());
    CHECK_FALSE(std::filesystem::exists(path));  // still the temporary
  }
  // Destroyed without commit(): nothing left behind, not even the temporary.
  CHECK_FALSE(std::filesystem::exists(path));
  CHECK(std::filesystem::is_empty(dir.path()));
  {
    OutputFile file(path);
    std::fputs("complete\n", file.get());
    file.commit();
  }
  CHECK(read_text_file(path) == "complete\n");
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()),
                      std::filesystem::directory_iterator{}) == 1);
}

TEST_CASE("an output file that cannot be opened is an OutputError naming it", "[csv][output]") {
  TempDir dir;
  const std::string path = (dir.path() / "no_such_dir" / "out.csv").string();
  try {
    OutputFile file(path);
    FAIL("expected an OutputError");
  } catch (const OutputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::StartsWith(path + ": cannot open for writing"));
  }
}
