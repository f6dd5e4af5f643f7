// Reading a numeric CSV time series (tiltsim's own output, or any file with a header of column
// names and rows of numbers) back into memory, for comparisons (csv_diff.hpp). Numbers are parsed
// exactly (std::from_chars), so a file written with shortest round-trip digits gives back the
// doubles that were written; "nan" and "inf" are read as such (so a comparison can reject them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tiltsim {

// [bytes] The largest CSV read (4 GiB), checked on the file's size before reading
// (tiltsim/io/input_file.hpp), so a sparse or runaway file is refused at once. The table keeps 8
// bytes per value, about half of the 14..25 characters tiltsim writes per value, so two files at
// the limit hold about 4 GB in memory; a run's CSV that large (warned about above 1 GB,
// output_estimate.hpp) is compared after decimating it (output.every).
constexpr std::uint64_t kMaxCsvBytes = std::uint64_t{4} << 30;
// [bytes] The longest line (1 MiB: tiltsim's rows are under 1 kB), so a file without newlines is
// not gathered into one string.
constexpr std::size_t kMaxCsvLineBytes = std::size_t{1} << 20;

struct CsvTable {
  std::string path;
  std::vector<std::string> columns;         // header names, in file order
  std::vector<std::vector<double>> values;  // values[column][row]
  std::vector<long> lines;                  // 1-based file line of each row

  std::size_t rows() const { return lines.size(); }
  std::optional<std::size_t> column_index(const std::string& name) const;
};

// Throws InputError "FILE: problem" or "FILE:LINE: problem" when the file cannot be read (not a
// regular file, larger than kMaxCsvBytes), holds a NUL byte or a line longer than
// kMaxCsvLineBytes, is empty, has an empty or duplicate column name, a row with the wrong number of
// fields or a field that is not a number.
CsvTable read_csv_table(const std::string& path);

}  // namespace tiltsim
