// Seeded randomness for run set-up: SplitMix64, portable and reproducible.
//
// std::uniform_real_distribution differs between standard libraries, so the
// mapping from bits to numbers is written out here: a run replays the same on
// every machine.
#pragma once

#include <cmath>
#include <cstdint>

namespace dynav {

// One SplitMix64 output for state x (the finaliser of Steele et al. 2014).
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The seed of run k of a world with seed s: SplitMix64(SplitMix64(s) + k).
// Distinct runs get unrelated streams, and run k replays alone.
inline std::uint64_t RunSeed(std::uint64_t world_seed, std::uint64_t run_index) {
  return SplitMix64(SplitMix64(world_seed) + run_index);
}

// A seed that depends on (seed, a, b) alone, for draws made by counter
// rather than in sequence (the sensor's, per tick and obstacle): nested
// SplitMix64, so neighbouring counters get unrelated streams.
inline std::uint64_t CounterSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return SplitMix64(SplitMix64(SplitMix64(seed) + a) + b);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  // The SplitMix64 sequence: each call advances the state by the golden gamma.
  std::uint64_t NextBits() {
    const std::uint64_t out = SplitMix64(state_);
    state_ += 0x9E3779B97F4A7C15ull;
    return out;
  }

  // Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(NextBits() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Two independent standard normal numbers (Box-Muller; 1 - U lies in
  // (0, 1], so the logarithm is finite).
  void Gaussians(double* a, double* b) {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - Uniform()));
    const double angle = 6.283185307179586 * Uniform();
    *a = radius * std::cos(angle);
    *b = radius * std::sin(angle);
  }

 private:
  std::uint64_t state_;
};

}  // namespace dynav
