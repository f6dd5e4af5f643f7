// Comparison of two CSV time series (csv_reader.hpp), in the manner of a check-case report: rows
// are matched by their t value, and for each compared column the largest deviation is reported with
// where it happened (t) and both values.
//
// Rows are matched by t whatever their order: each file's rows are taken in increasing t, rows
// with the same t in file order (the k-th row at a t in A meets the k-th row at that t in B, so a
// row repeated in both files matches its repeat; one repeated in only one file is a t value in
// only one file). Two files that list the matched rows in different orders differ (time_problem
// says where, rows_in_other_order is set), their values still compared; rows out of t order in
// the same way in both files only earn a note. A t that is NaN or infinite makes t unusable.
//
// Two values a, b agree when |a - b| <= atol + rtol * max(|a|, |b|) (symmetric in A and B). The
// comparison fails, whatever the tolerance, when a compared value is NaN or infinite in either
// file, when the compared column sets differ, or when the files' t values differ.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tiltsim/io/csv_reader.hpp"

namespace tiltsim {

struct DiffTolerance {
  double rtol = 0.0;  // relative
  double atol = 0.0;  // absolute, in the column's unit
};

struct ColumnDiff {
  std::string column;
  double max_abs = 0.0;     // largest |a - b| over the matched rows
  double max_rel = 0.0;     // largest |a - b| / max(|a|, |b|) (0 where both are 0)
  std::optional<double> t;  // [s] row of max_abs (the first such row); empty if no rows
  double a = 0.0, b = 0.0;  // the values there
  long outside = 0;         // rows outside the tolerance
  std::optional<double> first_outside_t;
  long non_finite = 0;  // rows where either value is NaN or inf
  std::optional<double> first_non_finite_t;

  bool ok() const { return outside == 0 && non_finite == 0; }
};

struct CsvDiff {
  std::vector<std::string> only_in_a;  // compared columns missing from B
  std::vector<std::string> only_in_b;  // compared columns missing from A
  long rows_a = 0, rows_b = 0;
  long rows_matched = 0;
  long times_only_in_a = 0, times_only_in_b = 0;
  std::optional<double> first_time_only_in_a, first_time_only_in_b;
  long repeated_a = 0, repeated_b = 0;  // rows whose t equals another row's t
  std::optional<double> first_repeated_a, first_repeated_b;
  std::string time_problem;          // non-empty when t is unusable (NaN, inf) or the orders differ
  bool rows_in_other_order = false;  // time_problem: the matched rows are in different orders
  std::string order_note;  // non-empty when rows are out of t order, the same way in both files
  std::vector<ColumnDiff> columns;  // in A's column order (columns present in both)

  bool times_match() const {
    return time_problem.empty() && times_only_in_a == 0 && times_only_in_b == 0;
  }
  bool columns_match() const { return only_in_a.empty() && only_in_b.empty(); }
  bool ok() const;  // within tolerance, same columns, same t's, all finite
};

// Compares `a` and `b`. `selected` restricts the comparison to those columns (t is always the
// key, never compared as a value); empty means every column of either file. Throws InputError when
// a file has no t column, a selected column is in neither file, or the selection is t alone.
CsvDiff diff_csv(const CsvTable& a, const CsvTable& b, const DiffTolerance& tolerance,
                 const std::vector<std::string>& selected = {});

}  // namespace tiltsim
