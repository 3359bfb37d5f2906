#include "report/number_format.h"

#include <cmath>
#include <cstdio>

namespace dynav::report {
namespace {

// Non-finite values spelled the same way on every platform.
bool FormatNonFinite(double x, std::string* out) {
  if (std::isnan(x))
    *out = "nan";
  else if (std::isinf(x))
    *out = x > 0 ? "inf" : "-inf";
  else
    return false;
  return true;
}

}  // namespace

std::string FormatG10(double x) { return FormatSignificant(x, 10); }

std::string FormatSignificant(double x, int digits) {
  std::string text;
  if (FormatNonFinite(x, &text)) return text;
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string FormatInterval(double lo, double hi, int decimals) {
  return "[" + FormatFixed(lo, decimals) + ", " + FormatFixed(hi, decimals) + "]";
}

std::string FormatFixed(double x, int decimals) {
  std::string text;
  if (FormatNonFinite(x, &text)) return text;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

std::string FormatTrimmed(double x, int max_decimals) {
  std::string text = FormatFixed(x, max_decimals);
  if (!std::isfinite(x) || text.find('.') == std::string::npos) return text;
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

}  // namespace dynav::report
