// Numbers as text: the one formatter every module uses (runs.csv, trace.csv,
// summaries, world.yaml, messages). Built on std::to_chars, which writes as
// printf does in the "C" locale whatever the process locale is; non-finite
// values are spelled inf, -inf and nan everywhere (what strtod reads back).
#pragma once

#include <string>

namespace dynav {

// At most digits significant digits, as %.{digits}g.
std::string FormatSignificant(double x, int digits);
// FormatSignificant(x, 10): the digits of runs.csv, trace.csv and the reports.
std::string FormatG10(double x);
// The double that FormatG10(x) reads back as (strtod, as runs.csv's reader
// does): x rounded to 10 significant digits, non-finite values unchanged.
double RoundG10(double x);
// Appends FormatG10(x) to *out (trace.csv's rows, without a temporary).
void AppendG10(double x, std::string* out);
// Fixed decimals, as %.{decimals}f, e.g. distances with 4 like the paper; a
// negative value that rounds to zero loses its sign ("0.00", not "-0.00").
std::string FormatFixed(double x, int decimals);
// Fixed decimals with trailing zeros dropped: 81.6, 131.35, 0.05 (the paper's means).
std::string FormatTrimmed(double x, int max_decimals);
// "[lo, hi]" with fixed decimals.
std::string FormatInterval(double lo, double hi, int decimals);
// The shortest text that strtod reads back to exactly x (world.yaml).
std::string FormatShortest(double x);

}  // namespace dynav
