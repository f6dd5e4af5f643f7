#include "tiltsim/io/csv_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tiltsim/core/error.hpp"

namespace tiltsim {
namespace {

constexpr const char* kTimeColumn = "t";

std::size_t time_index(const CsvTable& table) {
  const std::optional<std::size_t> index = table.column_index(kTimeColumn);
  if (!index)
    throw InputError(fmt::format("{}: no '{}' column to match rows by", table.path, kTimeColumn));
  return *index;
}

// Empty if t is finite and strictly increasing; else what is wrong, naming the file line.
std::string check_times(const CsvTable& table, const std::vector<double>& t) {
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (!std::isfinite(t[r])) {
      return fmt::format("{}:{}: t is {}", table.path, table.lines[r], t[r]);
    }
    if (r > 0 && !(t[r] > t[r - 1])) {
      return fmt::format("{}:{}: t = {} does not increase (after {})", table.path, table.lines[r],
                         t[r], t[r - 1]);
    }
  }
  return "";
}

}  // namespace

bool CsvDiff::ok() const {
  if (!columns_match() || !times_match()) return false;
  return std::all_of(columns.begin(), columns.end(), [](const ColumnDiff& c) { return c.ok(); });
}

CsvDiff diff_csv(const CsvTable& a, const CsvTable& b, const DiffTolerance& tolerance,
                 const std::vector<std::string>& selected) {
  const std::size_t ta = time_index(a);
  const std::size_t tb = time_index(b);
  CsvDiff diff;
  diff.rows_a = static_cast<long>(a.rows());
  diff.rows_b = static_cast<long>(b.rows());

  // The compared columns: the selection, or every column of either file; t is the key.
  std::vector<std::string> names;
  if (!selected.empty()) {
    for (const std::string& name : selected) {
      if (name == kTimeColumn) continue;
      if (!a.column_index(name) && !b.column_index(name)) {
        throw InputError(
            fmt::format("--columns: no column '{}' in {} or {}", name, a.path, b.path));
      }
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  } else {
    for (const std::string& name : a.columns) names.push_back(name);
    for (const std::string& name : b.columns) {
      if (!a.column_index(name)) names.push_back(name);
    }
    names.erase(std::remove(names.begin(), names.end(), kTimeColumn), names.end());
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // column index in a, in b
  for (const std::string& name : names) {
    const auto ia = a.column_index(name);
    const auto ib = b.column_index(name);
    if (!ib) diff.only_in_a.push_back(name);
    if (!ia) diff.only_in_b.push_back(name);
    if (ia && ib) {
      pairs.emplace_back(*ia, *ib);
      ColumnDiff c;
      c.column = name;
      diff.columns.push_back(c);
    }
  }

  const std::vector<double>& time_a = a.values[ta];
  const std::vector<double>& time_b = b.values[tb];
  diff.time_problem = check_times(a, time_a);
  if (diff.time_problem.empty()) diff.time_problem = check_times(b, time_b);
  if (!diff.time_problem.empty()) return diff;

  // Merge the two increasing t sequences; rows with equal t are compared.
  std::size_t ra = 0, rb = 0;
  while (ra < time_a.size() || rb < time_b.size()) {
    if (rb == time_b.size() || (ra < time_a.size() && time_a[ra] < time_b[rb])) {
      if (diff.times_only_in_a++ == 0) diff.first_time_only_in_a = time_a[ra];
      ++ra;
      continue;
    }
    if (ra == time_a.size() || time_b[rb] < time_a[ra]) {
      if (diff.times_only_in_b++ == 0) diff.first_time_only_in_b = time_b[rb];
      ++rb;
      continue;
    }
    const double t = time_a[ra];
    ++diff.rows_matched;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      ColumnDiff& c = diff.columns[i];
      const double va = a.values[pairs[i].first][ra];
      const double vb = b.values[pairs[i].second][rb];
      if (!std::isfinite(va) || !std::isfinite(vb)) {
        if (c.non_finite++ == 0) {  // the first non-finite pair is the one reported
          c.first_non_finite_t = t;
          c.t = t;
          c.a = va;
          c.b = vb;
          c.max_abs = std::numeric_limits<double>::infinity();
        }
        continue;
      }
      const double abs_dev = std::abs(va - vb);
      const double scale = std::max(std::abs(va), std::abs(vb));
      const double rel_dev = scale > 0.0 ? abs_dev / scale : 0.0;
      if (!(abs_dev <= tolerance.atol + tolerance.rtol * scale)) {
        if (c.outside++ == 0) c.first_outside_t = t;
      }
      c.max_rel = std::max(c.max_rel, rel_dev);
      if (c.non_finite == 0 && (!c.t || abs_dev > c.max_abs)) {
        c.max_abs = abs_dev;
        c.t = t;
        c.a = va;
        c.b = vb;
      }
    }
    ++ra;
    ++rb;
  }
  return diff;
}

}  // namespace tiltsim
