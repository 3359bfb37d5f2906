// Number-to-text conventions shared by every report file.
#pragma once

#include <string>

namespace dynav::report {

// %.10g; non-finite values as inf, -inf, nan (what strtod reads back).
std::string FormatG10(double x);
// Fixed decimals, e.g. distances with 4 like the paper; non-finite as FormatG10.
std::string FormatFixed(double x, int decimals);
// Fixed decimals with trailing zeros dropped: 81.6, 131.35, 0.05 (the paper's means).
std::string FormatTrimmed(double x, int max_decimals);
// %.*g, e.g. p-values with 4 significant digits.
std::string FormatSignificant(double x, int digits);
// "[lo, hi]" with fixed decimals.
std::string FormatInterval(double lo, double hi, int decimals);

}  // namespace dynav::report
