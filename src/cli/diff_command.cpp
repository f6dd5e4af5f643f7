#include "diff_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "help_text.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/io/csv_diff.hpp"
#include "tiltsim/io/csv_reader.hpp"

namespace tiltsim::cli {
namespace {

std::string or_dash(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : "-"; }

void print_report(const DiffOptions& o, const CsvDiff& d) {
  std::printf("tiltsim diff: A = %s (%ld rows), B = %s (%ld rows); rtol %s, atol %s\n",
              printable(o.path_a).c_str(), d.rows_a, printable(o.path_b).c_str(), d.rows_b,
              fmt::format("{}", o.rtol).c_str(), fmt::format("{}", o.atol).c_str());
  std::size_t width = 6;
  for (const ColumnDiff& c : d.columns) width = std::max(width, printable(c.column).size());
  std::printf("%s\n",
              fmt::format("{:<{}}  {:>11}  {:>9}  {:>24}  {:>24}  {:>9}  {:>7}  {}", "column",
                          width, "max |A-B|", "at t", "A", "B", "max rel", "outside", "status")
                  .c_str());
  for (const ColumnDiff& c : d.columns) {
    std::string status = "ok";
    if (c.non_finite > 0) {
      status = fmt::format("FAIL: non-finite in {} rows, first at t = {}", c.non_finite,
                           *c.first_non_finite_t);
    } else if (c.outside > 0) {
      status = fmt::format("FAIL: first outside at t = {}", *c.first_outside_t);
    }
    std::printf("%s\n",
                fmt::format("{:<{}}  {:>11.4g}  {:>9}  {:>24}  {:>24}  {:>9.3g}  {:>7}  {}",
                            printable(c.column), width, c.max_abs, or_dash(c.t),
                            c.t ? fmt::format("{}", c.a) : "-", c.t ? fmt::format("{}", c.b) : "-",
                            c.max_rel, c.outside, status)
                    .c_str());
  }
  for (const std::string& name : d.only_in_a)
    std::printf("FAIL: column '%s' only in A\n", printable(name).c_str());
  for (const std::string& name : d.only_in_b)
    std::printf("FAIL: column '%s' only in B\n", printable(name).c_str());
  if (!d.time_problem.empty()) std::printf("FAIL: %s\n", d.time_problem.c_str());
  if (d.times_only_in_a > 0) {
    std::printf("FAIL: %ld t values only in A (first t = %s)\n", d.times_only_in_a,
                or_dash(d.first_time_only_in_a).c_str());
  }
  if (d.times_only_in_b > 0) {
    std::printf("FAIL: %ld t values only in B (first t = %s)\n", d.times_only_in_b,
                or_dash(d.first_time_only_in_b).c_str());
  }
  if (!d.order_note.empty()) std::printf("note: %s\n", d.order_note.c_str());
  if (d.repeated_a > 0 || d.repeated_b > 0) {
    std::printf(
        "note: repeated t values: %ld rows in A (first t = %s), %ld in B (first t = %s); "
        "rows with the same t are matched in file order\n",
        d.repeated_a, or_dash(d.first_repeated_a).c_str(), d.repeated_b,
        or_dash(d.first_repeated_b).c_str());
  }
  const long failing = static_cast<long>(std::count_if(
      d.columns.begin(), d.columns.end(), [](const ColumnDiff& c) { return !c.ok(); }));
  if (d.ok()) {
    std::printf("OK: %zu columns agree over %ld rows matched by t\n", d.columns.size(),
                d.rows_matched);
    return;
  }
  std::vector<std::string> reasons;
  if (failing > 0)
    reasons.push_back(
        fmt::format("{} of {} columns outside tolerance or non-finite", failing, d.columns.size()));
  if (!d.columns_match())
    reasons.push_back(
        fmt::format("{} columns in only one file", d.only_in_a.size() + d.only_in_b.size()));
  if (!d.times_match()) {
    if (d.times_only_in_a + d.times_only_in_b > 0) {
      reasons.push_back(
          fmt::format("{} t values in only one file", d.times_only_in_a + d.times_only_in_b));
    }
    if (d.rows_in_other_order) {
      reasons.push_back("the rows are in another order (compared here matched by t)");
    } else if (!d.time_problem.empty()) {
      reasons.push_back("unusable t column");
    }
  }
  std::string line;
  for (const std::string& r : reasons) line += (line.empty() ? "" : "; ") + r;
  std::printf("DIFFERENT: %s (%ld rows matched by t)\n", line.c_str(), d.rows_matched);
}

}  // namespace

CLI::App* add_diff_subcommand(CLI::App& app, DiffOptions& options) {
  CLI::App* cmd =
      app.add_subcommand("diff", "Compare two CSV time series row by row, matched by t");
  cmd->add_option("a", options.path_a, "First CSV (A)")->required();
  cmd->add_option("b", options.path_b, "Second CSV (B)")->required();
  cmd->add_option("--rtol", options.rtol, "Relative tolerance (default 0)");
  cmd->add_option("--atol", options.atol, "Absolute tolerance (default 0)");
  cmd->add_option("--columns", options.columns, "Compare only these columns (comma-separated)")
      ->delimiter(',');
  cmd->footer(help_footer({
      {"Exit status",
       {"0  within tolerance: |a - b| <= atol + rtol * max(|a|, |b|) for every value compared",
        "1  outside it, or a NaN/inf, different columns or different t's", "2  unreadable input"}},
      examples({"tiltsim run scenarios/paper_pitch18.yaml -o euler.csv -q",
                "tiltsim run scenarios/paper_pitch18.yaml -o rk4.csv -q --integrator rk4",
                "tiltsim diff euler.csv rk4.csv --columns x,y,z --atol 1e-3"}),
  }));
  return cmd;
}

ExitCode diff_command(const DiffOptions& options) {
  if (!(options.rtol >= 0.0) || !(options.atol >= 0.0)) {
    throw InputError(
        fmt::format("--rtol and --atol must be >= 0 (got {}, {})", options.rtol, options.atol));
  }
  const CsvTable a = read_csv_table(options.path_a);
  const CsvTable b = read_csv_table(options.path_b);
  const CsvDiff diff = diff_csv(a, b, DiffTolerance{options.rtol, options.atol}, options.columns);
  print_report(options, diff);
  std::fflush(stdout);
  return diff.ok() ? ExitCode::kOk : ExitCode::kFailure;
}

}  // namespace tiltsim::cli
