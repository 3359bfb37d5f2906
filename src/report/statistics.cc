#include "report/statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dynav {

Interval WilsonInterval(std::int64_t successes, std::int64_t n, double z) {
  assert(successes >= 0 && successes <= n);
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denominator;
  // At p = 0 or 1 the bound is exactly 0 or 1; clamp away rounding noise.
  Interval interval{std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (successes == 0) interval.lo = 0.0;
  if (successes == n) interval.hi = 1.0;
  return interval;
}

double McNemarExactP(std::int64_t b, std::int64_t c) {
  assert(b >= 0 && c >= 0);
  const std::int64_t n = b + c;
  if (n == 0) return 1.0;
  const std::int64_t k = std::min(b, c);
  const double nn = static_cast<double>(n);
  const double kk = static_cast<double>(k);
  // log P[X = k]; the largest term of the lower tail because k <= n / 2.
  const double log_top = std::lgamma(nn + 1.0) - std::lgamma(kk + 1.0) -
                         std::lgamma(nn - kk + 1.0) - nn * std::log(2.0);
  // Sum the tail relative to P[X = k], walking down with the term ratio
  // P[X = i - 1] / P[X = i] = i / (n - i + 1), so nothing over- or underflows;
  // stop once the terms no longer change the sum.
  double relative_sum = 0.0;
  double term = 1.0;
  for (std::int64_t i = k; i >= 0; --i) {
    relative_sum += term;
    if (term < relative_sum * 1e-17) break;
    term *= static_cast<double>(i) / static_cast<double>(n - i + 1);
  }
  const double p = 2.0 * std::exp(log_top + std::log(relative_sum));
  return std::min(1.0, p);
}

MeanSd DescribeSample(const std::vector<double>& values) {
  MeanSd result;
  result.n = static_cast<std::int64_t>(values.size());
  if (values.empty()) return result;
  // Two passes: the mean first, then squared deviations from it, which keeps
  // the variance accurate when the values are large and close together.
  double sum = 0.0;
  for (double v : values) sum += v;
  result.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return result;
  double squares = 0.0;
  for (double v : values) squares += (v - result.mean) * (v - result.mean);
  result.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  return result;
}

}  // namespace dynav
