// core/random.hpp: the exact bits (so that a change of algorithm is caught), the independence of
// seeds and streams, and the moments of the uniform and normal draws.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tiltsim/core/random.hpp"

using tiltsim::Random;
using tiltsim::RandomStream;
using tiltsim::SplitMix64;

TEST_CASE("SplitMix64 gives the reference code's outputs for seed 1234567") {
  SplitMix64 g(1234567);
  CHECK(g.next() == 6457827717110365317ULL);
  CHECK(g.next() == 3203168211198807973ULL);
  CHECK(g.next() == 9817491932198370423ULL);
}

TEST_CASE("xoshiro256** gives the reference code's outputs from the state {1, 2, 3, 4}") {
  Random g = Random::from_state(1, 2, 3, 4);
  CHECK(g.next_u64() == 11520ULL);
  CHECK(g.next_u64() == 0ULL);
  CHECK(g.next_u64() == 1509978240ULL);
  CHECK(g.next_u64() == 1215971899390074240ULL);
}

// The values below were computed by an independent implementation (Python, same algorithms) and
// pin the stream derivation, the uniform and the polar method bit for bit.
TEST_CASE("a stream gives the same exact numbers for the same seed") {
  Random a(0, RandomStream::kTurbulence);
  CHECK(a.next_u64() == 13750505303560232696ULL);
  CHECK(a.next_u64() == 2697894149617051409ULL);
  CHECK(a.next_u64() == 12972421129751050304ULL);

  Random u(42, RandomStream::kFeedbackNoise);
  CHECK(u.uniform() == 0.18068208766378024);
  CHECK(u.uniform() == 0.8126023040093746);
  CHECK(u.uniform() == 0.7074746353251471);

  Random n(0, RandomStream::kTurbulence);
  CHECK(n.normal() == 0.44089207707377615);
  CHECK(n.normal() == -0.6355084620022571);
  CHECK(n.normal() == 0.3249410893711516);
  CHECK(n.normal() == 0.6265592868907448);

  Random s(0, RandomStream::kTurbulence, 3);
  CHECK(s.next_u64() == 8474013440414040479ULL);

  Random again(0, RandomStream::kTurbulence);
  Random other(0, RandomStream::kTurbulence);
  for (int i = 0; i < 1000; ++i) REQUIRE(again.normal() == other.normal());
}

TEST_CASE("different seeds, streams and substreams give different numbers") {
  const auto first = [](Random g) {
    std::vector<std::uint64_t> v;
    for (int i = 0; i < 4; ++i) v.push_back(g.next_u64());
    return v;
  };
  const auto base = first(Random(0, RandomStream::kTurbulence));
  CHECK(first(Random(1, RandomStream::kTurbulence)) != base);
  CHECK(first(Random(0, RandomStream::kFeedbackNoise)) != base);
  CHECK(first(Random(0, RandomStream::kTurbulence, 1)) != base);
  CHECK(first(Random(1, RandomStream::kFeedbackNoise)) !=
        first(Random(0, RandomStream::kGyroBias)));
  // Seed 1, stream 1 is not seed 0, stream 2 shifted (no additive key collisions).
  CHECK(first(Random(1, RandomStream::kTurbulence)) !=
        first(Random(0, RandomStream::kFeedbackNoise)));
}

// Moments over n = 1e6 draws, each bound 5 standard errors: the mean of N(0, 1) has standard error
// 1/sqrt(n) = 1e-3; its sample variance sqrt(2/n) = 1.41e-3 (normal fourth moment 3); the mean of
// U[0, 1) sqrt(1/12n) = 2.9e-4.
TEST_CASE("normal and uniform draws have the right moments over 1e6 draws") {
  constexpr int kDraws = 1000000;
  const double n = kDraws;
  Random g(7, RandomStream::kTurbulence);
  double sum = 0.0;
  double sum_sq = 0.0;
  double sum_4 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = g.normal();
    sum += x;
    sum_sq += x * x;
    sum_4 += x * x * x * x;
  }
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  CHECK(std::abs(mean) < 5.0 / std::sqrt(n));
  CHECK(std::abs(variance - 1.0) < 5.0 * std::sqrt(2.0 / n));
  CHECK(std::abs(sum_4 / n - 3.0) < 5.0 * std::sqrt(96.0 / n));  // Var(x^4) = 105 - 9 = 96

  Random h(7, RandomStream::kDispersion);
  double usum = 0.0;
  double umin = 1.0;
  double umax = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = h.uniform();
    usum += u;
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  CHECK(std::abs(usum / n - 0.5) < 5.0 * std::sqrt(1.0 / (12.0 * n)));
  CHECK(umin >= 0.0);
  CHECK(umax < 1.0);
}
