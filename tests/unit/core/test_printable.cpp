// Escaping of user text for messages (core/printable.hpp).
#include <catch2/catch.hpp>
#include <string>

#include "tiltsim/core/printable.hpp"

using tiltsim::printable;

TEST_CASE("printable keeps printable text, valid UTF-8 and backslashes as they are") {
  CHECK(printable("sim.dt: 0.001") == "sim.dt: 0.001");
  CHECK(printable("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x81") ==
        "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x81");
  CHECK(printable("C:\\path\\x1b") == "C:\\path\\x1b");
}

TEST_CASE("printable escapes control bytes, C1 controls, bidi overrides and invalid UTF-8") {
  CHECK(printable("\x1b[2J") == "\\x1b[2J");
  CHECK(printable("a\nb\rc\td") == "a\\nb\\rc\\td");
  CHECK(printable(std::string("x\0y", 3)) == "x\\x00y");
  CHECK(printable("\x7f") == "\\x7f");
  CHECK(printable("\xC2\x9B"
                  "2J") == "\\u009b2J");  // U+009B, CSI
  CHECK(printable("\xE2\x80\xAE"
                  "abc") == "\\u202eabc");                // U+202E, right-to-left override
  CHECK(printable("\xFF") == "\\xff");                    // never UTF-8
  CHECK(printable("\xC3") == "\\xc3");                    // truncated
  CHECK(printable("\xC0\xAF") == "\\xc0\\xaf");           // overlong
  CHECK(printable("\xED\xA0\x80") == "\\xed\\xa0\\x80");  // a surrogate
}

TEST_CASE("printable is idempotent and its output holds no control byte") {
  const std::string nasty = std::string("\x1b]0;title\x07\n\xFF\xC2\x85\0end", 15);
  const std::string once = printable(nasty);
  CHECK(printable(once) == once);
  for (const char c : once) {
    const auto byte = static_cast<unsigned char>(c);
    CHECK((byte >= 0x20 && byte != 0x7F));
  }
}
