#include "base/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace dynav {
namespace {

// Large enough for %.{p}f of any double with p <= 40 (DBL_MAX has 309 digits).
constexpr int kBufferSize = 360;

// Writes x to [first, last) in format fmt with precision (none when
// precision is empty); returns the end. Non-finite values are spelled the
// same on every platform.
char* Write(char* first, char* last, double x, std::chars_format fmt, std::optional<int> precision) {
  const char* special = std::isnan(x) ? "nan" : std::isinf(x) ? (x > 0 ? "inf" : "-inf") : nullptr;
  if (special != nullptr) {
    while (*special != '\0' && first != last) *first++ = *special++;
    return first;
  }
  const std::to_chars_result r = precision ? std::to_chars(first, last, x, fmt, *precision)
                                           : std::to_chars(first, last, x);
  return r.ec == std::errc() ? r.ptr : first;
}

std::string Text(double x, std::chars_format fmt, std::optional<int> precision) {
  char buffer[kBufferSize];
  return std::string(buffer, Write(buffer, buffer + sizeof buffer, x, fmt, precision));
}

}  // namespace

std::string FormatSignificant(double x, int digits) {
  return Text(x, std::chars_format::general, digits);
}

std::string FormatG10(double x) { return FormatSignificant(x, 10); }

double RoundG10(double x) {
  if (!std::isfinite(x)) return x;
  char buffer[kBufferSize];
  *Write(buffer, buffer + sizeof buffer - 1, x, std::chars_format::general, 10) = '\0';
  return std::strtod(buffer, nullptr);
}

void AppendG10(double x, std::string* out) {
  char buffer[kBufferSize];
  out->append(buffer, Write(buffer, buffer + sizeof buffer, x, std::chars_format::general, 10));
}

std::string FormatFixed(double x, int decimals) {
  std::string text = Text(x, std::chars_format::fixed, decimals);
  if (std::isfinite(x) && text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos)
    text.erase(0, 1);
  return text;
}

std::string FormatTrimmed(double x, int max_decimals) {
  std::string text = FormatFixed(x, max_decimals);
  if (!std::isfinite(x) || text.find('.') == std::string::npos) return text;
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

std::string FormatInterval(double lo, double hi, int decimals) {
  return "[" + FormatFixed(lo, decimals) + ", " + FormatFixed(hi, decimals) + "]";
}

std::string FormatShortest(double x) { return Text(x, std::chars_format::general, std::nullopt); }

}  // namespace dynav
