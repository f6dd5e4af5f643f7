// User text (keys, values, file names, --set arguments, CSV fields) as it may be shown on a
// terminal or written into a comment: every message that quotes such text passes it through
// printable(), so that no byte of it can move the cursor, clear the screen, start a new line in a
// log or a comment, or leave a lone byte a terminal decodes on its own.
//
// Escaped (everything else, valid UTF-8 included, is kept as is):
//   - C0 controls and DEL: \n, \r, \t by name, the others as \xNN (ESC is \x1b);
//   - a byte that is not part of valid UTF-8 (a lone 0xFF, a truncated or overlong sequence, an
//     encoded surrogate): \xNN for each such byte;
//   - C1 controls (U+0080..U+009F, which some terminals obey as escapes) and the bidirectional
//     overrides and isolates (U+202A..U+202E, U+2066..U+2069, which reorder what is displayed):
//     \uNNNN.
// A backslash is kept, so printable() is idempotent (printable(printable(s)) == printable(s)) and
// a Windows-style path reads as written; the escaped form is for display, not a lossless encoding.
#pragma once

#include <string>
#include <string_view>

namespace tiltsim {

std::string printable(std::string_view text);

}  // namespace tiltsim
