// The one integer rule and the one float rule (config/number_syntax.hpp, docs/formats.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "config/number_syntax.hpp"

using tiltsim::config::check_number;
using tiltsim::config::check_whole_number;

namespace {
bool whole_ok(const std::string& text, long expected) {
  long value = -12345;
  const auto c = check_whole_number(text, value);
  return c.syntax_ok && c.problem.empty() && value == expected;
}
bool number_ok(const std::string& text, double expected) {
  double value = -12345.0;
  const auto c = check_number(text, value);
  return c.syntax_ok && c.problem.empty() && value == expected;
}
std::string whole_problem(const std::string& text) {
  long value = 0;
  const auto c = check_whole_number(text, value);
  return c.syntax_ok ? c.problem : "not a whole number";
}
std::string number_problem(const std::string& text) {
  double value = 0;
  const auto c = check_number(text, value);
  return c.syntax_ok ? c.problem : "not a number";
}
}  // namespace

TEST_CASE("whole numbers are decimal [-+]?[0-9]+ without a leading zero") {
  CHECK(whole_ok("0", 0));
  CHECK(whole_ok("10", 10));
  CHECK(whole_ok("+7", 7));
  CHECK(whole_ok("-0", 0));
  CHECK(whole_ok("-42", -42));
  CHECK(whole_ok("9223372036854775807", 9223372036854775807L));
  CHECK(whole_problem("010").find("a leading zero is not accepted") == 0);
  CHECK(whole_problem("08").find("a leading zero is not accepted") == 0);
  CHECK(whole_problem("-010").find("a leading zero is not accepted") == 0);
  CHECK(whole_problem("0x10").find("hexadecimal numbers are not accepted") == 0);
  CHECK(whole_problem("0o10").find("octal and binary numbers are not accepted") == 0);
  CHECK(whole_problem("0b101").find("octal and binary numbers are not accepted") == 0);
  CHECK(whole_problem("1_000") == "digit separators ('_') are not accepted");
  CHECK(whole_problem("9223372036854775808").find("out of range") == 0);
  for (const char* text : {"", "+", "2.5", "1e3", "10.0", "ten", " 1", "1 ", "0x"}) {
    CHECK(whole_problem(text) == "not a whole number");
  }
}

TEST_CASE("numbers are YAML 1.2 core floats with the same leading-zero rule") {
  CHECK(number_ok("0.001", 0.001));
  CHECK(number_ok(".5", 0.5));
  CHECK(number_ok("5.", 5.0));
  CHECK(number_ok("+1.5e-3", 1.5e-3));
  CHECK(number_ok("-2E2", -200.0));
  CHECK(number_ok("10", 10.0));
  CHECK(number_ok("0", 0.0));
  CHECK(number_ok("0.0", 0.0));
  CHECK(number_problem("010").find("a leading zero is not accepted") == 0);
  CHECK(number_problem("00.5").find("a leading zero is not accepted") == 0);
  CHECK(number_problem("0x1p-10").find("hexadecimal numbers are not accepted") == 0);
  CHECK(number_problem(".inf") == "not finite");
  CHECK(number_problem("-.Inf") == "not finite");
  CHECK(number_problem(".NaN") == "not finite");
  for (const char* text : {"", ".", "e3", "1e", "1e+", "inf", "nan", "1_0.5", "1.2.3", "-.nan"}) {
    CHECK(number_problem(text) == "not a number");
  }
  CHECK(number_problem("1e999") == "not a number");  // "expected a number, got '1e999'"
}
