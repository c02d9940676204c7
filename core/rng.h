#pragma once
// Seeded random streams (docs/scenario.md, "Random streams"): one master seed per run, one independent stream per purpose.
// stream seed = splitmix64(master ^ purpose constant); each stream is a std::mt19937_64. The draws
// below use only the engine's raw 64-bit output (standardised), never std::*_distribution (whose
// algorithms differ between standard libraries), so the same seed gives the same numbers everywhere.
#include <cstdint>
#include <random>
#include <span>

namespace swarmform::core {

inline constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Purposes of the derived streams (the constants are arbitrary but fixed forever: changing one
// changes every result for that purpose).
enum class Stream : std::uint64_t {
  kPlacement = 0x706C6163656D6E74ULL,  // initial positions
  kPlanner = 0x706C616E6E657221ULL,    // seed handed to randomised planners
  kInformed = 0x696E666F726D6564ULL,   // which agents are informed
  kNoise = 0x6E6F697365212121ULL,      // reserved for sensing/actuation noise
};

inline std::uint64_t streamSeed(std::uint64_t master, Stream purpose) {
  return splitmix64(master ^ static_cast<std::uint64_t>(purpose));
}

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
// Uniform integer in [0, n) by rejection (no modulo bias). n > 0.
inline std::uint64_t uniformIndex(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return x % n;
}
// Fisher-Yates shuffle with uniformIndex.
template <typename T>
void shuffle(std::span<T> items, std::mt19937_64& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(uniformIndex(rng, i));
    std::swap(items[i - 1], items[j]);
  }
}

}  // namespace swarmform::core
