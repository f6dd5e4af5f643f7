// CSV reading (csv_reader.hpp) and comparison (csv_diff.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "test_support.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/csv_diff.hpp"
#include "tiltsim/io/csv_reader.hpp"

namespace {

struct TempCsv {
  std::string path;
  TempCsv(const std::string& name, const std::string& text)
      : path((tiltsim::test::scratch_root() / ("tiltsim_test_" + name)).string()) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempCsv() { std::remove(path.c_str()); }
};

tiltsim::CsvTable table(const std::string& name, const std::string& text) {
  const TempCsv f(name, text);
  return tiltsim::read_csv_table(f.path);
}

// The error reading `text`, with the file's path shown as "FILE".
std::string read_error(const std::string& name, const std::string& text) {
  const TempCsv f(name, text);
  try {
    tiltsim::read_csv_table(f.path);
  } catch (const tiltsim::InputError& e) {
    std::string what = e.what();
    if (what.rfind(f.path, 0) == 0) what = "FILE" + what.substr(f.path.size());
    return what;
  }
  return "";
}

const char* const kBase = "t,x,y\n0,1,10\n0.5,2,20\n1,3,30\n";

}  // namespace

TEST_CASE("read_csv_table reads the exact doubles, nan and inf, with or without CR") {
  const tiltsim::CsvTable t = table("read.csv", "t,a,b\r\n0,0.1,-nan\r\n0.001,1e-300,inf\r\n");
  REQUIRE(t.columns == std::vector<std::string>{"t", "a", "b"});
  REQUIRE(t.rows() == 2);
  CHECK(t.values[0][1] == 0.001);
  CHECK(t.values[1][0] == 0.1);
  CHECK(t.values[1][1] == 1e-300);
  CHECK(std::isnan(t.values[2][0]));
  CHECK(std::isinf(t.values[2][1]));
  CHECK(t.lines == std::vector<long>{2, 3});
  CHECK(*t.column_index("b") == 2);
  CHECK_FALSE(t.column_index("c").has_value());
}

TEST_CASE("read_csv_table rejects malformed files with their line") {
  CHECK(read_error("short.csv", "t,x\n0,1\n1\n") ==
        "FILE:3: 1 fields, expected 2 (one per column)");
  CHECK(read_error("text.csv", "t,x\n0,abc\n") == "FILE:2: column 'x': not a number: 'abc'");
  CHECK(read_error("partial.csv", "t,x\n0,1.5x\n") == "FILE:2: column 'x': not a number: '1.5x'");
  CHECK(read_error("emptyfield.csv", "t,x\n0,\n") == "FILE:2: column 'x': not a number: ''");
  CHECK(read_error("dup.csv", "t,x,x\n") == "FILE:1: duplicate column 'x'");
  CHECK(read_error("noname.csv", "t,,x\n") == "FILE:1: column 2 has no name");
  CHECK(read_error("empty.csv", "") == "FILE: file is empty (expected a header line)");
  CHECK(read_error("blank.csv", "t,x\n0,1\n\n1,2\n") == "FILE:3: empty line");
  CHECK(read_error("range.csv", "t,x\n0,1e400\n") == "FILE:2: column 'x': not a number: '1e400'");
}

TEST_CASE("diff of equal tables is ok with zero deviations") {
  const tiltsim::CsvDiff d = tiltsim::diff_csv(table("a.csv", kBase), table("b.csv", kBase), {});
  CHECK(d.ok());
  CHECK(d.rows_matched == 3);
  REQUIRE(d.columns.size() == 2);
  CHECK(d.columns[0].column == "x");
  CHECK(d.columns[0].max_abs == 0.0);
  CHECK(d.columns[0].t == 0.0);
}

TEST_CASE("diff reports the largest deviation, where, both values, and applies the tolerance") {
  const auto a = table("a.csv", kBase);
  const auto b = table("b.csv", "t,x,y\n0,1,10\n0.5,2.001,20.5\n1,3,30.25\n");
  const tiltsim::CsvDiff exact = tiltsim::diff_csv(a, b, {});
  CHECK_FALSE(exact.ok());
  const tiltsim::ColumnDiff& x = exact.columns[0];
  CHECK(x.max_abs == Approx(0.001).epsilon(1e-12));
  CHECK(x.t == 0.5);
  CHECK(x.a == 2.0);
  CHECK(x.b == 2.001);
  CHECK(x.outside == 1);
  CHECK(x.first_outside_t == 0.5);
  const tiltsim::ColumnDiff& y = exact.columns[1];
  CHECK(y.max_abs == 0.5);
  CHECK(y.t == 0.5);
  CHECK(y.outside == 2);
  CHECK(y.first_outside_t == 0.5);
  CHECK(y.max_rel == Approx(0.5 / 20.5).epsilon(1e-12));
  // |a - b| <= atol + rtol max(|a|, |b|): y's 0.5 at 20.5 needs rtol >= 0.0244.
  CHECK(tiltsim::diff_csv(a, b, {0.025, 0.0}).ok());
  CHECK_FALSE(tiltsim::diff_csv(a, b, {0.024, 0.0}).ok());
  CHECK(tiltsim::diff_csv(a, b, {0.0, 0.5}).ok());
  CHECK_FALSE(tiltsim::diff_csv(a, b, {0.0, 0.49}).ok());
  // Symmetric.
  CHECK(tiltsim::diff_csv(b, a, {0.025, 0.0}).ok());
  CHECK_FALSE(tiltsim::diff_csv(b, a, {0.024, 0.0}).ok());
}

TEST_CASE("NaN or inf fails whatever the tolerance, even when both files agree") {
  const auto n = table("n.csv", "t,x,y\n0,1,10\n0.5,nan,20\n1,3,30\n");
  const tiltsim::CsvDiff self = tiltsim::diff_csv(n, n, {1.0, 1e300});
  CHECK_FALSE(self.ok());
  CHECK(self.columns[0].non_finite == 1);
  CHECK(self.columns[0].first_non_finite_t == 0.5);
  CHECK(self.columns[1].ok());
  const auto i = table("i.csv", "t,x,y\n0,1,10\n0.5,2,inf\n1,3,30\n");
  CHECK_FALSE(tiltsim::diff_csv(table("a.csv", kBase), i, {1.0, 1e300}).ok());
}

TEST_CASE("different column sets fail; --columns restricts the comparison") {
  const auto a = table("a.csv", kBase);
  const auto fewer = table("fewer.csv", "t,x\n0,1\n0.5,2\n1,3\n");
  const tiltsim::CsvDiff d = tiltsim::diff_csv(a, fewer, {1, 1});
  CHECK_FALSE(d.ok());
  CHECK(d.only_in_a == std::vector<std::string>{"y"});
  CHECK(d.only_in_b.empty());
  CHECK(tiltsim::diff_csv(fewer, a, {1, 1}).only_in_b == std::vector<std::string>{"y"});
  CHECK(tiltsim::diff_csv(a, fewer, {}, {"x"}).ok());
  CHECK_FALSE(tiltsim::diff_csv(a, fewer, {}, {"x", "y"}).ok());
  CHECK_THROWS_AS(tiltsim::diff_csv(a, fewer, {}, {"z"}), tiltsim::InputError);
  // Column order does not matter, names do.
  CHECK(tiltsim::diff_csv(a, table("order.csv", "y,t,x\n10,0,1\n20,0.5,2\n30,1,3\n"), {}).ok());
}

TEST_CASE("different t's fail; rows are matched by t") {
  const auto a = table("a.csv", kBase);
  const tiltsim::CsvDiff missing =
      tiltsim::diff_csv(a, table("m.csv", "t,x,y\n0,1,10\n1,3,30\n"), {});
  CHECK_FALSE(missing.ok());
  CHECK(missing.times_only_in_a == 1);
  CHECK(missing.first_time_only_in_a == 0.5);
  CHECK(missing.rows_matched == 2);
  CHECK(missing.columns[0].ok());  // the matched rows agree
  const tiltsim::CsvDiff shifted =
      tiltsim::diff_csv(a, table("s.csv", "t,x,y\n0,1,10\n0.5000001,2,20\n1,3,30\n"), {1, 1});
  CHECK(shifted.times_only_in_a == 1);
  CHECK(shifted.times_only_in_b == 1);
  CHECK_FALSE(shifted.ok());
  const tiltsim::CsvDiff unordered =
      tiltsim::diff_csv(a, table("u.csv", "t,x,y\n0,1,10\n1,3,30\n0.5,2,20\n"), {});
  CHECK_FALSE(unordered.ok());
  CHECK(unordered.time_problem.find(":4: t = 0.5 does not increase (after 1)") !=
        std::string::npos);
  CHECK_THROWS_AS(tiltsim::diff_csv(a, table("no_t.csv", "x,y\n1,2\n"), {}), tiltsim::InputError);
}

TEST_CASE("rows are matched by t whatever their order; different orders are said to differ") {
  const auto a = table("a.csv", kBase);
  const tiltsim::CsvDiff swapped =
      tiltsim::diff_csv(a, table("u.csv", "t,x,y\n0,1,10\n1,3,30\n0.5,2,20\n"), {});
  CHECK(swapped.rows_in_other_order);
  CHECK(swapped.rows_matched == 3);
  CHECK(swapped.times_only_in_a + swapped.times_only_in_b == 0);
  CHECK(swapped.columns[0].ok());  // the values agree, matched by t
  CHECK(swapped.time_problem.find("the two files list their rows in different orders") !=
        std::string::npos);
  const auto u = table("u2.csv", "t,x,y\n0,1,10\n1,3,30\n0.5,2,20\n");
  const tiltsim::CsvDiff same_order = tiltsim::diff_csv(u, u, {});
  CHECK(same_order.ok());
  CHECK(same_order.order_note.find(":4: t = 0.5 does not increase (after 1)") != std::string::npos);
}

TEST_CASE("a repeated row matches its repeat; one in only one file is a t value in one file") {
  const auto r = table("r.csv", "t,x,y\n0,1,10\n0.5,2,20\n0.5,2,20\n1,3,30\n");
  const tiltsim::CsvDiff same = tiltsim::diff_csv(r, r, {});
  CHECK(same.ok());
  CHECK(same.rows_matched == 4);
  CHECK(same.repeated_a == 1);
  CHECK(same.first_repeated_a == 0.5);
  const tiltsim::CsvDiff one = tiltsim::diff_csv(table("a.csv", kBase), r, {});
  CHECK_FALSE(one.ok());
  CHECK(one.times_only_in_b == 1);
  CHECK(one.first_time_only_in_b == 0.5);
  CHECK(one.time_problem.empty());
}

TEST_CASE("a selection of t alone is refused: t is the key, not a compared column") {
  const auto a = table("a.csv", kBase);
  CHECK_THROWS_WITH(
      tiltsim::diff_csv(a, a, {}, {"t"}),
      Catch::Contains("t is the key column") && Catch::Contains("name at least one other column"));
  CHECK(tiltsim::diff_csv(a, a, {}, {"t", "x"}).ok());
}

TEST_CASE("read_csv_table refuses non-regular files, NUL bytes and endless lines") {
  CHECK_THROWS_WITH(tiltsim::read_csv_table("/dev/zero"),
                    "/dev/zero: cannot read: not a regular file (a character device)");
  const TempCsv nul("nul.csv", std::string("t,x\n0,\0\n", 8));
  CHECK_THROWS_WITH(tiltsim::read_csv_table(nul.path),
                    Catch::EndsWith(":2: NUL byte: this looks like a binary file, not CSV"));
  const TempCsv wide("wide.csv", "t,x\n0," + std::string(tiltsim::kMaxCsvLineBytes, '1') + "\n");
  CHECK_THROWS_WITH(tiltsim::read_csv_table(wide.path),
                    Catch::EndsWith(":2: line longer than 1 MiB (is this a CSV file?)"));
  const TempCsv no_newline("last.csv", "t,x\n0,1\n1,2");
  CHECK(tiltsim::read_csv_table(no_newline.path).rows() == 2);
}
