// FNV-1a, 64 bits (Fowler, Noll, Vo; the parameters of
// http://www.isthe.com/chongo/tech/comp/fnv/ and draft-eastlake-fnv): a fast, stable hash of bytes
// that tells one input text from another. Not cryptographic: anyone can make two texts with the
// same hash; it detects accidental change (a scenario edited since a run), not tampering.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace tiltsim {

inline constexpr std::uint64_t kFnv1a64Offset = 14695981039346656037ull;  // offset basis
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;          // 2^40 + 2^8 + 0xb3

// hash = offset; for each byte: hash = (hash XOR byte) * prime (mod 2^64).
constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnv1a64Offset) {
  for (const char c : bytes) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= kFnv1a64Prime;
  }
  return hash;
}

// The hash as 16 lowercase hexadecimal digits, most significant first.
inline std::string hex64(std::uint64_t value) {
  constexpr char kDigits[] = "0123456789abcdef";
  constexpr int kHexDigits = 16;
  std::string text(kHexDigits, '0');
  for (int i = kHexDigits - 1; i >= 0; --i) {
    text[static_cast<std::size_t>(i)] = kDigits[value & 0xfu];
    value >>= 4;
  }
  return text;
}

}  // namespace tiltsim
