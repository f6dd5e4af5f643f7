#include "tiltsim/io/csv_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstring>

#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/io/input_file.hpp"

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

namespace {

// Lines of an InputFile, read in large chunks; each line at most kMaxCsvLineBytes, none with a NUL.
class LineReader {
 public:
  explicit LineReader(InputFile& file) : file_(file) {}

  // The next line without its '\n' (a last line without one too); false at the end. `number` is
  // the line's number, for messages.
  bool next(std::string& line, long number) {
    line.clear();
    bool started = false;  // bytes of this line were read
    while (true) {
      if (pos_ == size_ && !refill()) return started;
      started = true;
      const char* start = buffer_.data() + pos_;
      const std::size_t available = size_ - pos_;
      const void* newline = std::memchr(start, '\n', available);
      const std::size_t length =
          newline != nullptr ? static_cast<std::size_t>(static_cast<const char*>(newline) - start)
                             : available;
      if (std::memchr(start, '\0', length) != nullptr) {
        throw InputError(fmt::format("{}:{}: NUL byte: this looks like a binary file, not CSV",
                                     printable(file_.path()), number));
      }
      if (line.size() + length > kMaxCsvLineBytes) {
        throw InputError(fmt::format("{}:{}: line longer than {} (is this a CSV file?)",
                                     printable(file_.path()), number,
                                     byte_limit_text(kMaxCsvLineBytes)));
      }
      line.append(start, length);
      pos_ += length;
      if (newline != nullptr) {
        ++pos_;
        return true;
      }
    }
  }

  // Nothing follows the line last returned.
  bool at_end() { return pos_ == size_ && !refill(); }

 private:
  bool refill() {
    pos_ = 0;
    size_ = done_ ? 0 : file_.read(buffer_.data(), buffer_.size());
    done_ = size_ == 0;
    return !done_;
  }

  InputFile& file_;
  std::vector<char> buffer_ = std::vector<char>(std::size_t{1} << 20);
  std::size_t pos_ = 0, size_ = 0;
  bool done_ = false;
};
}  // namespace

CsvTable read_csv_table(const std::string& path) {
  InputFile file(path, kMaxCsvBytes);
  LineReader lines(file);
  const std::string shown = printable(path);
  CsvTable table;
  table.path = path;
  std::string line;
  long number = 0;
  bool have_header = false;
  while (lines.next(line, number + 1)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!have_header) {
      if (line.empty())
        throw InputError(
            fmt::format("{}:{}: expected a header line of column names", shown, number));
      table.columns = split_fields(line);
      for (std::size_t i = 0; i < table.columns.size(); ++i) {
        const std::string& name = table.columns[i];
        if (name.empty())
          throw InputError(fmt::format("{}:{}: column {} has no name", shown, number, i + 1));
        if (std::find(table.columns.begin(), table.columns.begin() + static_cast<long>(i), name) !=
            table.columns.begin() + static_cast<long>(i)) {
          throw InputError(
              fmt::format("{}:{}: duplicate column '{}'", shown, number, printable(name)));
        }
      }
      table.values.assign(table.columns.size(), {});
      have_header = true;
      continue;
    }
    if (line.empty()) {
      // Only a trailing newline is allowed to leave an empty last line.
      if (lines.at_end()) break;
      throw InputError(fmt::format("{}:{}: empty line", shown, number));
    }
    const std::vector<std::string> fields = split_fields(line);
    if (fields.size() != table.columns.size()) {
      throw InputError(fmt::format("{}:{}: {} fields, expected {} (one per column)", shown, number,
                                   fields.size(), table.columns.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::optional<double> value = parse_number(fields[i]);
      if (!value) {
        throw InputError(fmt::format("{}:{}: column '{}': not a number: '{}'", shown, number,
                                     printable(table.columns[i]), printable(fields[i])));
      }
      table.values[i].push_back(*value);
    }
    table.lines.push_back(number);
  }
  if (!have_header)
    throw InputError(fmt::format("{}: file is empty (expected a header line)", shown));
  return table;
}

}  // namespace tiltsim
