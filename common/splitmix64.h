#pragma once
// SplitMix64 (Steele, Lea & Flood 2014): a 64-bit generator of fixed
// integer arithmetic, so the same seed gives the same numbers on every
// platform (std::uniform_real_distribution is implementation-defined).
// Used wherever a seed places something: ground objects, the wall jet's
// gust phases, synthetic clouds in tools and benchmarks.

#include <cstdint>

namespace brownout {

// The generator's output function: a well-mixed 64 bits from any state.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline constexpr std::uint64_t kSplitMix64Step = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio

// The top 53 bits of z as a double in [0, 1).
constexpr double unit_interval(std::uint64_t z) { return double(z >> 11) * 0x1.0p-53; }

struct SplitMix64 {
  std::uint64_t state = 0;
  constexpr std::uint64_t next() { return splitmix64_mix(state += kSplitMix64Step); }
  constexpr double uniform() { return unit_interval(next()); }  // [0, 1)
};

}  // namespace brownout
