// SplitMix64 and the run seeds: known answers from outside this code. A
// change here moves every run of every world, so it must be deliberate.
#include "base/random.h"

#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace dynav {
namespace {

// The published SplitMix64 reference outputs (Vigna's splitmix64.c, also the
// Rosetta Code task "Pseudo-random numbers/Splitmix64"): the first five
// numbers from state 1234567, and the first from state 0.
TEST(RandomTest, SplitMix64MatchesThePublishedSequence) {
  Random random(1234567);
  EXPECT_EQ(random.NextBits(), 6457827717110365317ull);
  EXPECT_EQ(random.NextBits(), 3203168211198807973ull);
  EXPECT_EQ(random.NextBits(), 9817491932198370423ull);
  EXPECT_EQ(random.NextBits(), 4593380528125082431ull);
  EXPECT_EQ(random.NextBits(), 16408922859458223821ull);
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFull);
}

// RunSeed(s, k) = SplitMix64(SplitMix64(s) + k), the values computed apart
// from this code by Python's arbitrary-precision integers:
//
//   M = (1 << 64) - 1
//   def mix(x):
//       x = (x + 0x9E3779B97F4A7C15) & M
//       x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M
//       x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & M
//       return x ^ (x >> 31)
//   def run_seed(s, k): return mix((mix(s) + k) & M)
TEST(RandomTest, RunSeedKnownAnswers) {
  EXPECT_EQ(RunSeed(1, 0), 6791897765849424158ull);
  EXPECT_EQ(RunSeed(1, 1), 9716232063330790915ull);
  EXPECT_EQ(RunSeed(1, 499), 9743730149589946601ull);
  EXPECT_EQ(RunSeed(0, 0), 12035550249420947055ull);
  EXPECT_EQ(RunSeed(42, 7), 18315876358090669558ull);
  // The sum wraps modulo 2^64 like the Python's "& M".
  EXPECT_EQ(RunSeed(std::numeric_limits<std::uint64_t>::max(), 3), 209967342931450243ull);
}

// Uniform() keeps the top 53 bits: the first number from state 1234567 is
// 6457827717110365317 >> 11 times 2^-53.
TEST(RandomTest, UniformUsesTheTop53Bits) {
  Random random(1234567);
  EXPECT_EQ(random.Uniform(), static_cast<double>(6457827717110365317ull >> 11) * 0x1.0p-53);
  Random again(1234567);
  EXPECT_DOUBLE_EQ(again.Uniform(10.0, 20.0), 10.0 + 10.0 * (static_cast<double>(6457827717110365317ull >> 11) * 0x1.0p-53));
}

}  // namespace
}  // namespace dynav
