// Small, dependency-free statistics for comparing planners (docs/STATISTICS.md).
#pragma once

#include <cstdint>
#include <vector>

namespace dynav {

// z for a two-sided 95% interval.
constexpr double kZ95 = 1.959964;

// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;

  bool Contains(double x) const { return lo <= x && x <= hi; }
};

// Wilson score interval for a binomial proportion successes / n.
// n == 0 gives [0, 1]: nothing is known.
Interval WilsonInterval(std::int64_t successes, std::int64_t n, double z = kZ95);

// Exact two-sided McNemar test from the discordant pair counts b and c:
// p = min(1, 2 P[X <= min(b, c)]) with X ~ Bin(b + c, 1/2); 1 when b + c == 0.
// Stable for b + c up to 10^6 and beyond (p may underflow to 0).
double McNemarExactP(std::int64_t b, std::int64_t c);

// Mean and sample standard deviation of a sample.
struct MeanSd {
  std::int64_t n = 0;
  double mean = 0.0;  // 0 when n == 0 (check n before showing it)
  double sd = 0.0;    // divides by n - 1; 0 when n < 2
};

MeanSd DescribeSample(const std::vector<double>& values);

}  // namespace dynav
