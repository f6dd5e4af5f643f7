// Random numbers that give the same bits on every build: the generator, its uniform and normal
// draws are written out here (no std:: distribution, whose algorithms are implementation-defined),
// and every stream is derived from the scenario's `seed` and a fixed stream id, so adding a stream
// never changes the numbers of another.
//
// Generator: xoshiro256** 1.0 (Blackman and Vigna, "Scrambled linear pseudorandom number
// generators", ACM TOMS 47(4), 2021; reference code prng.di.unimi.it/xoshiro256starstar.c), its
// 256-bit state filled by SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014; prng.di.unimi.it/splitmix64.c) as its authors recommend.
// Stream derivation: key = mix(mix(mix(seed) ^ stream) ^ substream), mix the SplitMix64 output
// function (a bijection of 64-bit words), then the state is four SplitMix64 outputs from key.
// Uniform: the top 53 bits, (x >> 11) * 2^-53, in [0, 1).
// Normal: Marsaglia's polar method (Marsaglia and Bray, "A convenient method for generating normal
// variables", SIAM Review 6(3), 1964), which needs only sqrt (exact in IEEE 754) and log; each
// accepted pair gives two draws, the second kept for the next call.
#pragma once

#include <cstdint>

namespace tiltsim {

// The random streams of a run. The numbers are fixed forever: a new stream takes a new number,
// and a stream's numbers depend only on (seed, its id, its substream).
enum class RandomStream : std::uint64_t {
  kTurbulence = 1,     // Dryden turbulence (model/wind.hpp)
  kFeedbackNoise = 2,  // measurement noise on the controller's feedback
  kGyroBias = 3,       // gyro-bias random walk
  kDispersion = 4,     // Monte Carlo parameter dispersion
  kFaults = 5,         // randomised faults
  kGusts = 6,          // randomised gusts
};

// The default of the scenario key `seed:` (scenario.hpp).
inline constexpr std::uint64_t kDefaultSeed = 0;

// SplitMix64's output function: a bijection of 64-bit words that mixes every bit into every bit.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// SplitMix64: a 64-bit generator used here only to fill xoshiro256**'s state.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}
  constexpr std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return splitmix64_mix(state_);
  }

 private:
  std::uint64_t state_;
};

// The 64-bit key of stream (seed, stream, substream); substream tells apart, e.g., the channels
// or the runs of one stream.
constexpr std::uint64_t stream_key(std::uint64_t seed, RandomStream stream,
                                   std::uint64_t substream = 0) {
  return splitmix64_mix(splitmix64_mix(splitmix64_mix(seed) ^ static_cast<std::uint64_t>(stream)) ^
                        substream);
}

class Random {
 public:
  // The stream (seed, stream, substream).
  Random(std::uint64_t seed, RandomStream stream, std::uint64_t substream = 0);
  // A generator whose xoshiro256** state comes from SplitMix64(key) directly (tests, tools).
  static Random from_key(std::uint64_t key);
  // A generator in the given xoshiro256** state (not all zero): the reference code's test vectors.
  static Random from_state(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3);

  std::uint64_t next_u64();  // xoshiro256**
  double uniform();          // in [0, 1), 53 random bits
  double normal();           // standard normal N(0, 1), Marsaglia polar

 private:
  explicit Random(std::uint64_t key, int /*tag*/);

  std::uint64_t s_[4];
  double spare_ = 0.0;  // the second draw of the last accepted polar pair
  bool has_spare_ = false;
};

}  // namespace tiltsim
