#include "tiltsim/io/csv_reader.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>

#include "tiltsim/core/error.hpp"

namespace tiltsim {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

// A whole field as a double; "nan", "inf", "-inf" included.
std::optional<double> parse_number(const std::string& field) {
  if (field.empty()) return std::nullopt;
  const char* first = field.data();
  const char* last = first + field.size();
  if (*first == '+') ++first;  // from_chars rejects a leading '+'
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) return std::nullopt;
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

}  // namespace

std::optional<std::size_t> CsvTable::column_index(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

CsvTable read_csv_table(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    throw InputError(fmt::format("{}: cannot read: is a directory", path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
  CsvTable table;
  table.path = path;
  std::string line;
  long number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!have_header) {
      if (line.empty())
        throw InputError(
            fmt::format("{}:{}: expected a header line of column names", path, number));
      table.columns = split_fields(line);
      for (std::size_t i = 0; i < table.columns.size(); ++i) {
        const std::string& name = table.columns[i];
        if (name.empty())
          throw InputError(fmt::format("{}:{}: column {} has no name", path, number, i + 1));
        if (std::find(table.columns.begin(), table.columns.begin() + static_cast<long>(i), name) !=
            table.columns.begin() + static_cast<long>(i)) {
          throw InputError(fmt::format("{}:{}: duplicate column '{}'", path, number, name));
        }
      }
      table.values.assign(table.columns.size(), {});
      have_header = true;
      continue;
    }
    if (line.empty()) {
      // Only a trailing newline is allowed to leave an empty last line.
      if (in.peek() == std::ifstream::traits_type::eof()) break;
      throw InputError(fmt::format("{}:{}: empty line", path, number));
    }
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != table.columns.size()) {
      throw InputError(fmt::format("{}:{}: {} fields, expected {} (one per column)", path, number,
                                   fields.size(), table.columns.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::optional<double> value = parse_number(fields[i]);
      if (!value) {
        throw InputError(fmt::format("{}:{}: column '{}': not a number: '{}'", path, number,
                                     table.columns[i], fields[i]));
      }
      table.values[i].push_back(*value);
    }
    table.lines.push_back(number);
  }
  if (in.bad()) throw InputError(fmt::format("{}: read failed: {}", path, std::strerror(errno)));
  if (!have_header)
    throw InputError(fmt::format("{}: file is empty (expected a header line)", path));
  return table;
}

}  // namespace tiltsim
