// The one number formatter (src/base/number_format.h) against printf in the
// "C" locale, the text every report file had before it.
#include "base/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace dynav {
namespace {

std::string Printf(const char* format, int precision, double x) {
  char text[400];
  std::snprintf(text, sizeof text, format, precision, x);
  return text;
}

TEST(NumberFormatTest, MatchesPrintfOnRandomAndEdgeValues) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<double> values = {0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 123456789.0, 1234567890123.0, 1e-5,
                                9.9999999995, 0.5, 2.5, 1e21, -1e-300, 5e-324,
                                std::numeric_limits<double>::max()};
  for (int i = 0; i < 2000; ++i) values.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  for (double x : values) {
    EXPECT_EQ(FormatG10(x), Printf("%.*g", 10, x)) << x;
    EXPECT_EQ(FormatSignificant(x, 3), Printf("%.*g", 3, x)) << x;
    std::string text;
    AppendG10(x, &text);
    EXPECT_EQ(text, Printf("%.*g", 10, x)) << x;
    if (std::abs(x) < 1e15) {
      std::string fixed = Printf("%.*f", 4, x);
      if (fixed == "-0.0000") fixed = "0.0000";
      EXPECT_EQ(FormatFixed(x, 4), fixed) << x;
    }
    // RoundG10 is FormatG10's text read back.
    const double read_back = std::strtod(FormatG10(x).c_str(), nullptr);
    EXPECT_TRUE(RoundG10(x) == read_back && std::signbit(RoundG10(x)) == std::signbit(read_back)) << x;
    // The shortest text reads back to the same double.
    EXPECT_EQ(std::strtod(FormatShortest(x).c_str(), nullptr), x) << FormatShortest(x);
  }
}

TEST(NumberFormatTest, GoldenTexts) {
  EXPECT_EQ(FormatG10(0.1), "0.1");
  EXPECT_EQ(FormatG10(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(FormatG10(1e21), "1e+21");
  EXPECT_EQ(FormatFixed(-0.001, 2), "0.00");
  EXPECT_EQ(FormatFixed(-0.006, 2), "-0.01");
  EXPECT_EQ(FormatTrimmed(131.350, 4), "131.35");
  EXPECT_EQ(FormatTrimmed(81.0, 2), "81");
  EXPECT_EQ(FormatInterval(0.25, 0.5, 3), "[0.250, 0.500]");
  EXPECT_EQ(FormatShortest(0.1), "0.1");
  EXPECT_EQ(FormatShortest(1e21), "1e+21");
  EXPECT_EQ(FormatShortest(2.0), "2");
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::string& text : {FormatG10(inf), FormatFixed(inf, 2), FormatShortest(inf)}) EXPECT_EQ(text, "inf");
  EXPECT_EQ(FormatG10(-inf), "-inf");
  EXPECT_EQ(FormatG10(-std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatFixed(std::nan(""), 3), "nan");
}

}  // namespace
}  // namespace dynav
