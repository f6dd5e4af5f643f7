#include "config/input_guard.hpp"

#include <fmt/format.h>

#include <cstdint>

#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/io/input_file.hpp"

namespace tiltsim {
namespace {

struct Position {
  long line = 1;    // 1-based
  long column = 1;  // 1-based, in characters
};

[[noreturn]] void fail_at(const std::string& file, const Position& at, const std::string& key_path,
                          const std::string& problem) {
  throw InputError(fmt::format("{}:{}:{}: {}: {}", printable(file), at.line, at.column,
                               key_path.empty() ? "(document)" : key_path, problem));
}

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// Length of the UTF-8 sequence led by `lead`, 0 if `lead` cannot start one.
std::size_t sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;  // continuation byte, overlong lead (C0, C1) or beyond U+10FFFF (F5..FF)
}

}  // namespace

std::string read_input_file(const std::string& path) {
  return tiltsim::read_input_file(path, kMaxInputBytes);
}

void check_input_text(std::string_view text, const std::string& file, const std::string& key_path) {
  if (starts_with(text, "\xFF\xFE") || starts_with(text, "\xFE\xFF") ||
      starts_with(text, std::string_view("\x00\x00\xFE\xFF", 4))) {
    fail_at(file, {}, key_path,
            "the file is UTF-16 or UTF-32 encoded; tiltsim reads UTF-8 only (convert it, e.g. "
            "with iconv -t UTF-8)");
  }
  Position at;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = sequence_length(lead);
    if (length == 0 || i + length > text.size()) {
      fail_at(file, at, key_path, fmt::format("not valid UTF-8 (byte 0x{:02X})", lead));
    }
    std::uint32_t code = length == 1 ? lead : (lead & (0x7Fu >> length));
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) {
        fail_at(file, at, key_path,
                fmt::format("not valid UTF-8 (byte 0x{:02X} followed by 0x{:02X})", lead, next));
      }
      code = (code << 6) | (next & 0x3Fu);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
    if (overlong || surrogate || code > 0x10FFFF) {
      fail_at(file, at, key_path,
              fmt::format("not valid UTF-8 (U+{:04X} encoded at byte 0x{:02X})", code, lead));
    }
    // YAML's c-printable: tab, LF, CR, U+0020..U+007E, U+0085, U+00A0..U+FFFD without the
    // non-characters U+FFFE/U+FFFF, and the supplementary planes. A byte-order mark only first.
    const bool control = (code < 0x20 && code != '\t' && code != '\n' && code != '\r') ||
                         code == 0x7F || (code >= 0x80 && code <= 0x9F && code != 0x85) ||
                         code == 0xFFFE || code == 0xFFFF || (code == 0xFEFF && i != 0);
    if (control) {
      fail_at(file, at, key_path,
              code == 0 ? std::string("NUL byte: this looks like a binary file, not YAML")
                        : fmt::format("control character U+{:04X} is not allowed in YAML", code));
    }
    if (code == '\n') {
      ++at.line;
      at.column = 1;
    } else {
      ++at.column;
    }
    i += length;
  }
}

}  // namespace tiltsim
