#pragma once
// Seeded random streams (docs/scenario.md, "Random streams"): one master seed per run, one independent stream per purpose.
// stream seed = splitmix64(master ^ purpose constant); each stream is a std::mt19937_64. The draws
// below use only the engine's raw 64-bit output (standardised), never std::*_distribution (whose
// algorithms differ between standard libraries), so the same seed gives the same numbers everywhere.
#include <cmath>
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
  kNoise = 0x6E6F697365212121ULL,      // reserved
  // The uncertainty models (docs/uncertainty.md): one stream each, so switching one model on or off
  // never changes another's draws.
  kSensing = 0x73656E73696E6721ULL,    // measurement noise, detection, field of view
  kComm = 0x636F6D6D6C696E6BULL,       // packet loss per link per step
  kActuation = 0x6163747561746521ULL,  // velocity noise, per-agent speed limits
  kFaults = 0x6661756C74732121ULL,     // which agents fail, when (rate), drift directions
  kHeading = 0x68656164696E6721ULL,    // initial heading estimates (reference.heading_estimates: random)
};

inline std::uint64_t streamSeed(std::uint64_t master, Stream purpose) {
  return splitmix64(master ^ static_cast<std::uint64_t>(purpose));
}

// A counter-based draw sequence keyed by (stream seed, a, b): the same numbers whatever order the
// keys are visited in (so per-agent draws inside a parallel loop are identical for any thread count).
// A splitmix64 sequence started at splitmix64(seed ^ splitmix64(a) ^ splitmix64(b ^ c0)).
class KeyedDraws {
 public:
  KeyedDraws(std::uint64_t stream_seed, std::uint64_t a, std::uint64_t b = 0)
      : state_(splitmix64(stream_seed ^ splitmix64(a) ^ splitmix64(b ^ 0xA5A5A5A55A5A5A5AULL))) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return splitmix64(state_);
  }
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  // Standard normal (Box-Muller on two uniforms; 1 - u keeps the logarithm finite).
  double gaussian() {
    const double u1 = 1.0 - uniform01(), u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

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
