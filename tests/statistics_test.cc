// Goldens computed outside the code (python3 with mpmath / exact fractions).
#include "report/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynav {
namespace {

TEST(WilsonIntervalTest, MatchesPaperTableGoldens) {
  struct Case {
    int successes;
    double lo, hi;
  };
  for (const Case& c : {Case{10, 0.2993, 0.7007}, Case{1, 0.0089, 0.2361}, Case{13, 0.4329, 0.8188},
                        Case{0, 0.0, 0.1611}, Case{18, 0.6990, 0.9721}}) {
    const Interval interval = WilsonInterval(c.successes, 20);
    EXPECT_NEAR(interval.lo, c.lo, 5e-5) << c.successes << "/20";
    EXPECT_NEAR(interval.hi, c.hi, 5e-5) << c.successes << "/20";
  }
}

TEST(WilsonIntervalTest, EdgesAreExact) {
  EXPECT_EQ(WilsonInterval(0, 20).lo, 0.0);
  EXPECT_EQ(WilsonInterval(20, 20).hi, 1.0);
  const Interval none = WilsonInterval(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(WilsonIntervalTest, ContainsTheEstimateAndNarrowsWithN) {
  const Interval small = WilsonInterval(5, 20);
  const Interval large = WilsonInterval(250, 1000);
  EXPECT_TRUE(small.Contains(0.25));
  EXPECT_TRUE(large.Contains(0.25));
  EXPECT_LT(large.hi - large.lo, small.hi - small.lo);
}

TEST(McNemarExactPTest, SmallGoldens) {
  EXPECT_NEAR(McNemarExactP(1, 9), 22.0 / 1024.0, 1e-15);
  EXPECT_NEAR(McNemarExactP(9, 1), 22.0 / 1024.0, 1e-15);
  EXPECT_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_EQ(McNemarExactP(5, 5), 1.0);
  EXPECT_NEAR(McNemarExactP(3, 4), 1.0, 1e-12);  // 2 * P[X <= 3] = 1 for Bin(7, 1/2)
  EXPECT_NEAR(McNemarExactP(10, 30), 0.0022214337732293643, 1e-13);
  EXPECT_NEAR(McNemarExactP(100, 140), 0.011664092317677663, 1e-12);
  EXPECT_NEAR(McNemarExactP(950, 1050), 0.026824146240280695, 1e-11);
}

TEST(McNemarExactPTest, StableForAMillionPairs) {
  EXPECT_NEAR(McNemarExactP(499000, 501000), 0.045608299865382086, 1e-8);
  EXPECT_NEAR(McNemarExactP(499500, 500500), 0.31779469136330554, 1e-8);
  EXPECT_EQ(McNemarExactP(500000, 500000), 1.0);
  // 2^-999999 underflows: the answer is 0, not NaN.
  const double tiny = McNemarExactP(0, 1000000);
  EXPECT_FALSE(std::isnan(tiny));
  EXPECT_EQ(tiny, 0.0);
}

TEST(DescribeSampleTest, PaperTableOneColumns) {
  // Table I, A_Iterations and A_Distance; the paper's MEAN row says 81.6 and
  // 106.6925. Standard deviations from python3 statistics.stdev.
  const std::vector<double> iterations = {75, 99,  69,  102, 106, 32, 139, 14, 24, 55,
                                          99, 102, 101, 67,  60,  99, 186, 62, 99, 42};
  const std::vector<double> distance = {98.0244,  137.1787, 92.4386,  139.3503, 141.6934,
                                        43.4264,  160.6102, 17.9706,  32.5269,  75.5391,
                                        137.1787, 139.3503, 138.7645, 91.267,   82.6102,
                                        137.1787, 188.5563, 85.8528,  137.1787, 57.1543};
  const MeanSd it = DescribeSample(iterations);
  EXPECT_EQ(it.n, 20);
  EXPECT_NEAR(it.mean, 81.6, 1e-12);
  EXPECT_NEAR(it.sd, 40.457124803530235, 1e-10);
  const MeanSd d = DescribeSample(distance);
  EXPECT_NEAR(d.mean, 106.692505, 1e-10);
  EXPECT_NEAR(d.sd, 45.90777848172154, 1e-10);
}

TEST(DescribeSampleTest, SmallSamplesAndLargeOffsets) {
  EXPECT_EQ(DescribeSample({}).n, 0);
  EXPECT_EQ(DescribeSample({}).mean, 0.0);
  const MeanSd one = DescribeSample({7.5});
  EXPECT_EQ(one.mean, 7.5);
  EXPECT_EQ(one.sd, 0.0);
  EXPECT_NEAR(DescribeSample({1e9 + 1, 1e9 + 2, 1e9 + 3}).sd, 1.0, 1e-9);
}

}  // namespace
}  // namespace dynav
