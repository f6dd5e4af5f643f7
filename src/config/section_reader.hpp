// Reading one configuration map through its key table (key_table.hpp): each value is taken by its
// entry, which gives its kind, length, range and names, so the checks and their located messages
// ("FILE:LINE:COL: key.path: must be > 0 (got -1)") are the table's. A key missing from the table,
// or read as another kind than its entry's, is a bug (std::logic_error).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/key_table.hpp"
#include "config/yaml_reader.hpp"
#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/core/state.hpp"

namespace tiltsim::config {

struct Interval {
  double min = 0.0;
  double max = 0.0;
};

// The checks of one entry on a value already taken (for values a cross-check locates later).
double read_number(const YamlValue& v, const KeySpec& spec);
long read_whole_number(const YamlValue& v, const KeySpec& spec);
Eigen::Vector3d read_vector3(const YamlValue& v, const KeySpec& spec);
RotorVector read_vector4(const YamlValue& v, const KeySpec& spec);
Interval read_interval(const YamlValue& v, const KeySpec& spec);
std::string read_name(const YamlValue& v, const KeySpec& spec);  // one of spec.names

// The message for `x` outside `bounds` ("must be > 0 (got -1)"), or "" when inside.
std::string bounds_problem(const Bounds& bounds, double x, std::string_view x_text);

class SectionReader {
 public:
  SectionReader(YamlValue map, const Section& section);  // fails unless a map, like MapReader

  const Section& section() const { return section_; }
  const KeySpec& spec(std::string_view key) const;  // the key's entry

  bool has(std::string_view key) const;  // MapReader::has: the key is accepted
  YamlValue take(std::string_view key);  // the raw value (call for an optional key when has())

  double number(std::string_view key);
  long whole_number(std::string_view key);
  bool boolean(std::string_view key);
  Eigen::Vector3d vector3(std::string_view key);
  RotorVector vector4(std::string_view key);
  Interval interval(std::string_view key);
  std::vector<YamlValue> maps(std::string_view key);  // kMapList: a non-empty sequence

  // kName: the enumerator of `table` the value names.
  template <class Enum, std::size_t N>
  Enum enumerator(std::string_view key, const EnumNames<Enum, N>& table) {
    const std::string name = read_name(take(key), checked(key, ValueKind::kName));
    const std::optional<Enum> value = enum_from_name(table, name);
    if (!value) throw std::logic_error("key table and enum table disagree on " + name);
    return *value;
  }

  void finish() const { map_.finish(); }

 private:
  const KeySpec& checked(std::string_view key, ValueKind kind) const;  // spec(), of that kind

  const Section& section_;
  MapReader map_;
};

}  // namespace tiltsim::config
