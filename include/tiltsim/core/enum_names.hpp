// The spellings of an enum, written once: a constexpr table of {enumerator, name} pairs beside the
// enum, from which the name lookups in both directions and the "expected: a, b" lists of error
// messages are generated. A table lists every enumerator once, in declaration order
// (lists_each_enumerator_in_order checks the order; each enum's tests check the round trip).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace tiltsim {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

template <class Enum, std::size_t N>
using EnumNames = std::array<EnumName<Enum>, N>;

// The enumerator spelled `name` (exactly, case-sensitive); nullopt for any other string.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> enum_from_name(const EnumNames<Enum, N>& table,
                                             std::string_view name) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// The name of `value`: the first entry for it in the table.
template <class Enum, std::size_t N>
constexpr std::string_view enum_name(const EnumNames<Enum, N>& table, Enum value) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return {};  // only for a value outside the table
}

// The names in table order, joined: "euler, rk4"; with `last_separator` " or ": "a, b or c".
template <class Enum, std::size_t N>
std::string enum_name_list(const EnumNames<Enum, N>& table, std::string_view separator = ", ",
                           std::string_view last_separator = {}) {
  if (last_separator.empty()) last_separator = separator;
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 < N ? separator : last_separator;
    out += table[i].name;
  }
  return out;
}

// True when entry i names the enumerator of value i, for a table with one entry per enumerator of
// an enum numbered 0, 1, ... (the default numbering): static_assert it beside the table.
template <class Enum, std::size_t N>
constexpr bool lists_each_enumerator_in_order(const EnumNames<Enum, N>& table) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(static_cast<std::underlying_type_t<Enum>>(table[i].value)) != i) {
      return false;
    }
  }
  return true;
}

}  // namespace tiltsim
