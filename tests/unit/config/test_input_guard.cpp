// Checks on input bytes before parsing (input_guard.hpp) and how files are read.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/input_guard.hpp"
#include "test_support.hpp"
#include "tiltsim/core/error.hpp"

using namespace tiltsim;

namespace {

// The InputError message check_input_text() gives, or "" when the text passes.
std::string guard_message(const std::string& text) {
  try {
    check_input_text(text, "f.yaml", "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string read_message(const std::string& path) {
  try {
    read_input_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A fresh directory under the build's temporary area, removed at the end of the test.
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    path = tiltsim::test::scratch_root() /
           ("tiltsim_guard_" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_CASE("valid UTF-8, tabs, CR LF and a leading byte-order mark pass") {
  CHECK(guard_message(
            "mass: 0.468\t# kg\r\nname: \xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x81\n") == "");
  CHECK(guard_message("\xEF\xBB\xBFmass: 1\n") == "");
}

TEST_CASE("an invalid UTF-8 byte is located by line and character column") {
  // Line 2: 'n', 'a', ':', ' ', 'é' (one character, two bytes), then the stray byte: column 6.
  CHECK(guard_message("mass: 1\nna: \xC3\xA9\xFF\n") ==
        "f.yaml:2:6: (document): not valid UTF-8 (byte 0xFF)");
}

TEST_CASE("truncated, overlong and surrogate sequences are not UTF-8") {
  CHECK(guard_message("a: \xE2\x82") == "f.yaml:1:4: (document): not valid UTF-8 (byte 0xE2)");
  CHECK(guard_message("a: \xE2\x82x") ==
        "f.yaml:1:4: (document): not valid UTF-8 (byte 0xE2 followed by 0x78)");
  CHECK(guard_message("a: \xC0\xAF").find("f.yaml:1:4: (document): not valid UTF-8 (byte 0xC0)") ==
        0);
  CHECK(guard_message("a: \xE0\x80\xAF").find("not valid UTF-8 (U+002F encoded") !=
        std::string::npos);
  CHECK(guard_message("a: \xED\xA0\x80").find("not valid UTF-8 (U+D800 encoded") !=
        std::string::npos);
  CHECK(guard_message("a: \xF4\x90\x80\x80").find("not valid UTF-8") != std::string::npos);
}

TEST_CASE("control characters and NUL bytes are refused, naming the character") {
  CHECK(guard_message("a: \x1B[31mred\n") ==
        "f.yaml:1:4: (document): control character U+001B is not allowed in YAML");
  CHECK(guard_message(std::string("a: 1\n\0\0", 7)) ==
        "f.yaml:2:1: (document): NUL byte: this looks like a binary file, not YAML");
  CHECK(guard_message("a: \xC2\x9B"
                      "1m\n")
            .find("U+009B") != std::string::npos);  // C1 CSI
  CHECK(guard_message("a: 1\n\xEF\xBB\xBF").find("2:1: (document): control character U+FEFF") !=
        std::string::npos);  // a byte-order mark only at the start
}

TEST_CASE("UTF-16 and UTF-32 files are named as such") {
  CHECK(guard_message(std::string("\xFF\xFEm\0a\0", 6))
            .find("f.yaml:1:1: (document): the file is UTF-16") == 0);
  CHECK(guard_message(std::string("\0\0\xFE\xFF", 4)).find("UTF-16 or UTF-32") !=
        std::string::npos);
}

TEST_CASE("the key path of a sub-file names the document") {
  try {
    check_input_text("mass: \x01", "v.yaml", "vehicle");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "v.yaml:1:7: vehicle: control character U+0001 is not allowed in YAML");
  }
}

TEST_CASE("read_input_file reads a regular file whole, up to the size limit") {
  ScratchDir dir;
  const std::string ok = (dir.path / "ok.yaml").string();
  const std::string big = (dir.path / "big.yaml").string();
  {
    std::ofstream(ok) << "mass: 1\n";
    std::ofstream out(big);
    out << std::string(kMaxInputBytes, '#');
  }
  CHECK(read_input_file(ok) == "mass: 1\n");
  CHECK(read_input_file(big).size() == kMaxInputBytes);  // exactly at the limit is allowed
  { std::ofstream(big, std::ios::app) << "\n"; }
  CHECK(read_message(big) ==
        big + ": file is too large (more than 4194304 bytes; the limit is 4 MiB)");
}

TEST_CASE("read_input_file refuses what is not a regular file, without blocking") {
  ScratchDir dir;
  const std::string fifo = (dir.path / "pipe.yaml").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // Opening a FIFO with no writer would block forever; it is refused from stat() alone.
  CHECK(read_message(fifo) == fifo + ": cannot read: not a regular file (a named pipe)");
  CHECK(read_message(dir.path.string()) == dir.path.string() + ": cannot read: is a directory");
  CHECK(read_message("/dev/zero") ==
        "/dev/zero: cannot read: not a regular file (a character device)");
  CHECK(read_message((dir.path / "missing.yaml").string()) ==
        (dir.path / "missing.yaml").string() + ": cannot read: No such file or directory");
}
