// The keys of a configuration map, declared once as data: name, kind of value, unit, range,
// required or not, description. The strict loader reads every key through its entry
// (section_reader.hpp: the type, length, range and name checks and their messages come from it)
// and `tiltsim schema` writes the JSON Schema from the same entries (schema.hpp), so the two
// cannot drift. Checks that relate several values (sim.dt within sim.duration, strictly increasing
// times) stay in loader.cpp; an entry's `code_checks` names them for the schema's description.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "tiltsim/core/enum_names.hpp"

namespace tiltsim::config {

// A view of a constexpr array (C++17 has no std::span).
template <class T>
struct Span {
  const T* items = nullptr;
  std::size_t count = 0;
  constexpr const T* begin() const { return items; }
  constexpr const T* end() const { return items + count; }
  constexpr std::size_t size() const { return count; }
  constexpr bool empty() const { return count == 0; }
};

template <class T, std::size_t N>
constexpr Span<T> span_of(const T (&items)[N]) {
  return {items, N};
}
template <class T, std::size_t N>
constexpr Span<T> span_of(const std::array<T, N>& items) {
  return {items.data(), N};
}

// The names of an {enum, name} table (enum_names.hpp), in its order.
template <class Enum, std::size_t N>
constexpr std::array<std::string_view, N> names_of(const EnumNames<Enum, N>& table) {
  std::array<std::string_view, N> names{};
  for (std::size_t i = 0; i < N; ++i) names[i] = table[i].name;
  return names;
}

enum class ValueKind {
  kNumber,       // a finite number
  kWholeNumber,  // an integer
  kBoolean,      // true or false
  kName,         // one of `names` (an enum's spellings)
  kVector,       // exactly `length` numbers
  kInterval,     // [min, max], two numbers with min < max
  kMap,          // a map: the keys of `section`
  kMapList,      // a non-empty sequence of maps, each with the keys of `section`
  kFileOrMap,    // the map of `section` inline, or the path of a file holding it
};

enum class BoundKind { kNone, kInclusive, kExclusive };

// A range on a number (on each element of a vector or interval). The loader's message for a value
// outside it is "must be > 0 (got -1)" for one bound and "must lie in (-90, 90) degrees (got 90)"
// for two; `said_unit` (" degrees", " deg/s") follows the bounds in the message and `note` ends it.
struct Bounds {
  BoundKind lower = BoundKind::kNone;
  double min = 0.0;
  BoundKind upper = BoundKind::kNone;
  double max = 0.0;
  std::string_view said_unit;
  std::string_view note;
  constexpr bool any() const { return lower != BoundKind::kNone || upper != BoundKind::kNone; }
};

constexpr Bounds above(double min, std::string_view said_unit = {}, std::string_view note = {}) {
  return {BoundKind::kExclusive, min, BoundKind::kNone, 0.0, said_unit, note};
}
constexpr Bounds at_least(double min, std::string_view said_unit = {}) {
  return {BoundKind::kInclusive, min, BoundKind::kNone, 0.0, said_unit, {}};
}
constexpr Bounds between(double min, double max, std::string_view said_unit) {  // (min, max)
  return {BoundKind::kExclusive, min, BoundKind::kExclusive, max, said_unit, {}};
}

struct Section;

struct KeySpec {
  std::string_view key;
  ValueKind kind = ValueKind::kNumber;
  bool required = false;
  std::string_view unit;  // SI or the unit the key's name says ("deg"); empty: none
  std::string_view description;
  Bounds bounds{};                   // the value's, or each element's
  int length = 0;                    // kVector: 3 or 4
  const Section* section = nullptr;  // kMap, kMapList, kFileOrMap
  // kFileOrMap: a second form the map may take, chosen by another key (the gains of
  // controller.law: full_pose); nullptr: none.
  const Section* other_section = nullptr;
  Span<std::string_view> names{};  // kName
  std::string_view name_noun;      // kName: "integrator" in "unknown integrator 'x'"
  std::string_view code_checks;    // what the loader checks beyond this entry, in words
};

// One form a map may take (a scenario is closed loop or open loop): the keys it must have and
// those it must not have. When a section lists forms, a map matches exactly one of them.
struct Variant {
  std::string_view description;
  Span<std::string_view> required;
  Span<std::string_view> forbidden;
};

struct Section {
  std::string_view title;  // "vehicle", "sim.abort"
  std::string_view description;
  Span<KeySpec> keys;
  Span<Variant> variants{};
};

// Entries by kind (each sets every field, so a table reads as a list of keys).
constexpr KeySpec number_key(std::string_view key, bool required, std::string_view unit,
                             std::string_view description, Bounds bounds = {},
                             std::string_view code_checks = {}) {
  return {key, ValueKind::kNumber, required, unit, description, bounds, 0, nullptr, nullptr, {},
          {},  code_checks};
}
constexpr KeySpec whole_number_key(std::string_view key, bool required,
                                   std::string_view description, Bounds bounds) {
  return {
      key, ValueKind::kWholeNumber, required, {}, description, bounds, 0, nullptr, nullptr, {}, {},
      {}};
}
constexpr KeySpec boolean_key(std::string_view key, bool required, std::string_view description) {
  return {key, ValueKind::kBoolean, required, {}, description, {}, 0, nullptr, nullptr, {}, {}, {}};
}
constexpr KeySpec name_key(std::string_view key, bool required, std::string_view description,
                           Span<std::string_view> names, std::string_view noun,
                           std::string_view code_checks = {}) {
  return {key, ValueKind::kName, required, {},    description, {},
          0,   nullptr,          nullptr,  names, noun,        code_checks};
}
constexpr KeySpec vector_key(std::string_view key, bool required, std::string_view unit,
                             std::string_view description, int length, Bounds bounds = {},
                             std::string_view code_checks = {}) {
  return {
      key, ValueKind::kVector, required, unit, description, bounds, length, nullptr, nullptr, {},
      {},  code_checks};
}
constexpr KeySpec interval_key(std::string_view key, bool required, std::string_view unit,
                               std::string_view description, Bounds bounds) {
  return {
      key, ValueKind::kInterval, required, unit, description, bounds, 2, nullptr, nullptr, {}, {},
      {}};
}
constexpr KeySpec section_key(std::string_view key, ValueKind kind, bool required,
                              std::string_view description, const Section& section) {
  return {key, kind, required, {}, description, {}, 0, &section, nullptr, {}, {}, {}};
}
// A kFileOrMap whose map takes one of two forms (`section` or `other_section`).
constexpr KeySpec section_key(std::string_view key, ValueKind kind, bool required,
                              std::string_view description, const Section& section,
                              const Section& other_section) {
  return {key, kind, required, {}, description, {}, 0, &section, &other_section, {}, {}, {}};
}

// The entry for `key` in `section`; nullptr if it has none.
constexpr const KeySpec* find_key(const Section& section, std::string_view key) {
  for (const KeySpec& spec : section.keys) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

}  // namespace tiltsim::config
