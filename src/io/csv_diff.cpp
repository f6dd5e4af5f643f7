#include "tiltsim/io/csv_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"

namespace tiltsim {
namespace {

constexpr const char* kTimeColumn = "t";

std::size_t time_index(const CsvTable& table) {
  const std::optional<std::size_t> index = table.column_index(kTimeColumn);
  if (!index)
    throw InputError(
        fmt::format("{}: no '{}' column to match rows by", printable(table.path), kTimeColumn));
  return *index;
}

// Empty if every t is finite; else the first that is not, naming the file line.
std::string check_finite_times(const CsvTable& table, const std::vector<double>& t) {
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (!std::isfinite(t[r])) {
      return fmt::format("{}:{}: t is {}", printable(table.path), table.lines[r], t[r]);
    }
  }
  return "";
}

// Where t first decreases in file order ("FILE:LINE: t = 0.5 does not increase (after 1)"), or "".
std::string first_decrease(const CsvTable& table, const std::vector<double>& t) {
  for (std::size_t r = 1; r < t.size(); ++r) {
    if (t[r] < t[r - 1]) {
      return fmt::format("{}:{}: t = {} does not increase (after {})", printable(table.path),
                         table.lines[r], t[r], t[r - 1]);
    }
  }
  return "";
}

// Rows whose t equals an earlier row's t, and the first such t.
void count_repeats(const std::vector<double>& t, const std::vector<std::size_t>& order,
                   long& repeated, std::optional<double>& first) {
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (t[order[k]] == t[order[k - 1]]) {
      if (repeated++ == 0) first = t[order[k]];
    }
  }
}

// Row indices sorted by t; rows with equal t keep their file order.
std::vector<std::size_t> order_by_t(const std::vector<double>& t) {
  std::vector<std::size_t> order(t.size());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(),
                   [&t](std::size_t i, std::size_t j) { return t[i] < t[j]; });
  return order;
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
        throw InputError(fmt::format("--columns: no column '{}' in {} or {}", printable(name),
                                     printable(a.path), printable(b.path)));
      }
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    if (names.empty()) {
      throw InputError(fmt::format(
          "--columns: {} is the key column (rows are matched by it); name at least one other "
          "column",
          kTimeColumn));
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
  diff.time_problem = check_finite_times(a, time_a);
  if (diff.time_problem.empty()) diff.time_problem = check_finite_times(b, time_b);
  if (!diff.time_problem.empty()) return diff;

  // Rows are matched by t whatever their order in the files: each file's rows sorted by t (rows
  // with equal t in file order, so the k-th row at a t in A meets the k-th at that t in B).
  const std::vector<std::size_t> order_a = order_by_t(time_a);
  const std::vector<std::size_t> order_b = order_by_t(time_b);
  count_repeats(time_a, order_a, diff.repeated_a, diff.first_repeated_a);
  count_repeats(time_b, order_b, diff.repeated_b, diff.first_repeated_b);
  std::vector<std::pair<std::size_t, std::size_t>> matched;  // row in a, row in b
  std::size_t ka = 0, kb = 0;
  while (ka < order_a.size() || kb < order_b.size()) {
    const std::size_t ra = ka < order_a.size() ? order_a[ka] : 0;
    const std::size_t rb = kb < order_b.size() ? order_b[kb] : 0;
    if (kb == order_b.size() || (ka < order_a.size() && time_a[ra] < time_b[rb])) {
      if (diff.times_only_in_a++ == 0) diff.first_time_only_in_a = time_a[ra];
      ++ka;
      continue;
    }
    if (ka == order_a.size() || time_b[rb] < time_a[ra]) {
      if (diff.times_only_in_b++ == 0) diff.first_time_only_in_b = time_b[rb];
      ++kb;
      continue;
    }
    matched.emplace_back(ra, rb);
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
    ++ka;
    ++kb;
  }

  // The files' orders: the matched rows in A's file order must be in B's file order too.
  std::sort(matched.begin(), matched.end());
  bool same_order = true;
  for (std::size_t k = 1; k < matched.size(); ++k) {
    same_order = same_order && matched[k].second > matched[k - 1].second;
  }
  std::string decrease = first_decrease(a, time_a);
  if (decrease.empty()) decrease = first_decrease(b, time_b);
  if (!same_order) {
    diff.time_problem = decrease + ": the two files list their rows in different orders";
    diff.rows_in_other_order = true;
  } else if (!decrease.empty()) {
    diff.order_note = decrease + ": the rows are not in t order, in the same order in both files";
  }
  return diff;
}

}  // namespace tiltsim
