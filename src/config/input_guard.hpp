// Checks on a YAML input file before the YAML parser sees it, so that hostile or accidental bytes
// fail with a located message instead of reaching yaml-cpp (or a terminal) unchecked:
//   - size: at most kMaxInputBytes (checked by the shared guard, tiltsim/io/input_file.hpp)
//   (yaml-cpp keeps about 85 bytes of memory per byte of text, so
//     4 MiB of YAML is about 350 MB while parsing);
//   - encoding: UTF-8 only (a UTF-16/32 byte-order mark is named), no invalid or overlong
//     sequences, no surrogates;
//   - characters: no control characters other than tab, line feed and carriage return (YAML's
//     c-printable set), so a message quoting the file cannot carry terminal escapes.
// Nesting depth is bounded by yaml-cpp 0.7 itself (its DepthGuard stops at 500 levels, see
// yaml_reader.cpp); aliases are shared nodes in yaml-cpp, never expanded, so an alias bomb costs
// no memory (tests/bad_inputs/alias_bomb.yaml).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace tiltsim {

constexpr std::size_t kMaxInputBytes = std::size_t{4} << 20;  // [bytes] 4 MiB

// Reads `path` whole through the input guard of every file tiltsim reads (io/input_file.hpp): an
// existing regular file (not a directory, device, FIFO or socket, refused before it is opened) of
// at most kMaxInputBytes. Throws InputFileError "PATH: cannot read: REASON" or "PATH: file is too
// large ..." (which load_section relocates to the key that named the file).
std::string read_input_file(const std::string& path);

// Throws InputError "FILE:LINE:COL: KEY_PATH: problem" (1-based, column in characters) for the
// first byte sequence that breaks the rules above; `key_path` names the document (e.g.
// "vehicle"), empty for a top-level file.
void check_input_text(std::string_view text, const std::string& file, const std::string& key_path);

}  // namespace tiltsim
