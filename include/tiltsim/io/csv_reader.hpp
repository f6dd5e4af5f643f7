// Reading a numeric CSV time series (tiltsim's own output, or any file with a header of column
// names and rows of numbers) back into memory, for comparisons (csv_diff.hpp). Numbers are parsed
// exactly (std::from_chars), so a file written with shortest round-trip digits gives back the
// doubles that were written; "nan" and "inf" are read as such (so a comparison can reject them).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tiltsim {

struct CsvTable {
  std::string path;
  std::vector<std::string> columns;         // header names, in file order
  std::vector<std::vector<double>> values;  // values[column][row]
  std::vector<long> lines;                  // 1-based file line of each row

  std::size_t rows() const { return lines.size(); }
  std::optional<std::size_t> column_index(const std::string& name) const;
};

// Throws InputError "FILE: problem" or "FILE:LINE: problem" when the file cannot be read, is
// empty, has an empty or duplicate column name, a row with the wrong number of fields or a field
// that is not a number.
CsvTable read_csv_table(const std::string& path);

}  // namespace tiltsim
