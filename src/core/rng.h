// cohbench core — reproducible random streams.
//
// One 64-bit user seed (--seed) feeds every stream; independent streams (replicate k, thread t,
// purpose p) are derived by SplitMix64 mixing, so results depend only on (seed, stream id), never
// on scheduling.
#pragma once
#include <cstdint>
#include <random>

namespace cohbench {

/// SplitMix64 finaliser: a bijective 64-bit mix used to derive stream seeds.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// Seed for stream `stream` derived from the user seed.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ splitmix64(stream + 0x632BE59BD9B4E019ULL));
}

/// The project's generator type (64-bit Mersenne twister; fully specified by the standard, so
/// streams are identical across compilers).
using Rng = std::mt19937_64;

inline Rng make_rng(std::uint64_t seed, std::uint64_t stream = 0) { return Rng(derive_seed(seed, stream)); }

/// Default user seed when --seed is not given.
inline constexpr std::uint64_t kDefaultSeed = 20230915ULL;

}  // namespace cohbench
