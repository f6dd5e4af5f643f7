// The one integer rule and the one float rule for every number tiltsim reads from YAML (files and
// --set values alike; docs/formats.md "Numbers"), a subset of the YAML 1.2 core schema that reads
// the same in YAML 1.1 and 1.2 and in every tool, or is refused:
//   whole number: [-+]?[0-9]+ in decimal. No leading zero ("010": YAML 1.1 reads it as octal 8,
//                 YAML 1.2 as 10, so it is refused rather than guessed), no 0x/0o/0b prefix, no
//                 '_' separators, no exponent or fraction ("2.5", "1e3" are not whole numbers).
//   number:       a whole number as above, or [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
//                 with the same leading-zero rule on the digits before the point ("0.5" and
//                 "0.0" are fine, "00.5" is not); .inf/.nan (any case, signed) are recognised and
//                 then refused as not finite; hexadecimal floats are refused.
// Values are converted exactly (std::from_chars: the nearest double).
#pragma once

#include <string>
#include <string_view>

namespace tiltsim::config {

// "" when `text` is a whole number by the rule above (its value in `value`), else the problem
// ("a leading zero is not accepted ...", "out of range", or "" with `syntax_ok` false when it is
// simply not a number).
struct NumberCheck {
  bool syntax_ok = false;  // the text is a number of this kind (or is refused for a reason below)
  std::string problem;     // empty when accepted
};

NumberCheck check_whole_number(std::string_view text, long& value);
NumberCheck check_number(std::string_view text, double& value);  // non-finite: problem set

}  // namespace tiltsim::config
