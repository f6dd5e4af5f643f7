// FNV-1a 64 (core/fnv1a.hpp) against the reference values of the FNV test suite.
#include <catch2/catch.hpp>

#include "tiltsim/core/fnv1a.hpp"

TEST_CASE("FNV-1a 64 gives the reference values") {
  CHECK(tiltsim::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(tiltsim::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(tiltsim::fnv1a64("foobar") == 0x85944171f73967e8ull);
  static_assert(tiltsim::fnv1a64("") == tiltsim::kFnv1a64Offset, "usable at compile time");
}

TEST_CASE("the hash as 16 lowercase hex digits") {
  CHECK(tiltsim::hex64(0) == "0000000000000000");
  CHECK(tiltsim::hex64(0xcbf29ce484222325ull) == "cbf29ce484222325");
  CHECK(tiltsim::hex64(~0ull) == "ffffffffffffffff");
}
