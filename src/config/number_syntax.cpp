#include "config/number_syntax.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

namespace tiltsim::config {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view without_sign(std::string_view text) {
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) text.remove_prefix(1);
  return text;
}

// Digits only (at least one).
bool all_digits(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    if (!is_digit(c)) return false;
  }
  return true;
}

// The refusal for a number written in a base prefix or with a leading zero, or "".
std::string notation_problem(std::string_view text) {
  const std::string_view body = without_sign(text);
  if (body.size() > 1 && body[0] == '0') {
    const char second = body[1];
    if (second == 'x' || second == 'X') {
      return "hexadecimal numbers are not accepted (write it in decimal)";
    }
    if (second == 'o' || second == 'O' || second == 'b' || second == 'B') {
      return "octal and binary numbers are not accepted (write it in decimal)";
    }
    if (is_digit(second)) {
      return "a leading zero is not accepted (YAML 1.1 reads 010 as octal 8, YAML 1.2 as 10; "
             "write the number without it)";
    }
  }
  return "";
}

// YAML 1.2 core float: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
bool is_core_float(std::string_view text) {
  std::string_view s = without_sign(text);
  std::size_t i = 0;
  std::size_t integer_digits = 0;
  while (i < s.size() && is_digit(s[i])) ++i, ++integer_digits;
  std::size_t fraction_digits = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i, ++fraction_digits;
  }
  if (integer_digits == 0 && fraction_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exponent_start = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    if (i == exponent_start) return false;
  }
  return i == s.size();
}

// .inf, .Inf, .INF with an optional sign: +1/-1; .nan, .NaN, .NAN: 0; anything else: nullopt.
bool is_special(std::string_view text, double& value) {
  const std::string_view body = without_sign(text);
  const bool negative = !text.empty() && text[0] == '-';
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    value = negative ? -std::numeric_limits<double>::infinity()
                     : std::numeric_limits<double>::infinity();
    return true;
  }
  if (body.size() == text.size() && (body == ".nan" || body == ".NaN" || body == ".NAN")) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  return false;
}

}  // namespace

NumberCheck check_whole_number(std::string_view text, long& value) {
  const std::string_view body = without_sign(text);
  // "010", "0x10", "0o7", "0b1": number-like, refused for their notation.
  const bool prefixed =
      body.size() > 2 && body[0] == '0' && std::isalpha(static_cast<unsigned char>(body[1])) != 0;
  if (prefixed || (all_digits(body) && body.size() > 1 && body[0] == '0')) {
    const std::string notation = notation_problem(text);
    if (!notation.empty()) return {true, notation};
  }
  if (body.find('_') != std::string_view::npos &&
      body.find_first_not_of("0123456789_") == std::string_view::npos) {
    return {true, "digit separators ('_') are not accepted"};
  }
  if (!all_digits(body)) return {false, ""};
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    return {true, "out of range (a whole number lies within +-9223372036854775807)"};
  }
  if (ec != std::errc() || ptr != last) return {false, ""};
  return {true, ""};
}

NumberCheck check_number(std::string_view text, double& value) {
  if (is_special(text, value)) return {true, "not finite"};
  const std::string_view body = without_sign(text);
  if (body.size() > 1 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) {
    return {true, notation_problem(text)};
  }
  if (!is_core_float(text)) {
    const std::string notation = notation_problem(text);
    if (!notation.empty() && body.size() > 1 &&
        (body[1] == 'o' || body[1] == 'O' || body[1] == 'b' || body[1] == 'B')) {
      return {true, notation};
    }
    return {false, ""};
  }
  // The digits before the point (or the exponent): no leading zero.
  std::size_t integer_digits = 0;
  while (integer_digits < body.size() && is_digit(body[integer_digits])) ++integer_digits;
  if (integer_digits > 1 && body[0] == '0') return {true, notation_problem(text)};
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) return {false, ""};  // "expected a number, got '1e999'"
  if (ec != std::errc() || ptr != last) return {false, ""};
  return {true, ""};
}

}  // namespace tiltsim::config
