#include "cli/sweep_grid.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "dynav/input_error.h"

namespace dynav::cli {
namespace {

constexpr size_t kMaxAxisValues = 1000;

[[noreturn]] void Fail(const std::string& text, const std::string& why) {
  throw InputError("dynav", "--vary '" + text + "': " + why +
                                " (expected KEY=V1,V2,... or KEY=FROM:TO:STEP, e.g. obstacles.count=1,5,10)");
}

bool ParseReal(const std::string& word, double* x) {
  char* end = nullptr;
  *x = std::strtod(word.c_str(), &end);
  return !word.empty() && *end == '\0' && std::isfinite(*x);
}

std::string FormatValue(double x) {
  if (x == 0) x = 0;  // no "-0"
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

std::vector<std::string> RangeValues(const std::string& text, const std::string& range) {
  std::vector<std::string> parts;
  std::stringstream in(range);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  double from = 0, to = 0, step = 0;
  if (parts.size() != 3 || range.back() == ':' || !ParseReal(parts[0], &from) || !ParseReal(parts[1], &to) ||
      !ParseReal(parts[2], &step))
    Fail(text, "a range is FROM:TO:STEP of three numbers");
  if (step <= 0) Fail(text, "the range's STEP must be > 0");
  if (to < from) Fail(text, "the range's TO is below its FROM");
  // A tolerance of a millionth of a step keeps 0.5:3:0.5 ending at 3.
  const double count = std::floor((to - from) / step + 1e-6) + 1;
  if (count > static_cast<double>(kMaxAxisValues))
    Fail(text, "the range has more than " + std::to_string(kMaxAxisValues) + " values");
  std::vector<std::string> values;
  for (int i = 0; i < static_cast<int>(count); ++i) values.push_back(FormatValue(from + i * step));
  return values;
}

// A value as part of a folder name: no '/' (a map path) nor spaces.
std::string FolderSafe(std::string value) {
  for (char& c : value)
    if (c == '/' || c == '\\' || c == ' ' || c == '\t') c = '-';
  return value;
}

}  // namespace

SweepAxis ParseSweepAxis(const std::string& text) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos) Fail(text, "no '='");
  SweepAxis axis;
  axis.key = text.substr(0, equals);
  if (axis.key.empty()) Fail(text, "no key before '='");
  const std::string values = text.substr(equals + 1);
  if (values.empty()) Fail(text, "no values after '='");
  if (values.find(':') != std::string::npos) {
    axis.values = RangeValues(text, values);
  } else {
    std::stringstream in(values);
    for (std::string value; std::getline(in, value, ',');) {
      if (value.empty()) Fail(text, "an empty value");
      axis.values.push_back(value);
    }
    if (values.back() == ',') Fail(text, "an empty value");
  }
  if (axis.values.size() > kMaxAxisValues)
    Fail(text, "more than " + std::to_string(kMaxAxisValues) + " values");
  std::set<std::string> seen;
  for (const std::string& value : axis.values)
    if (!seen.insert(value).second) Fail(text, "the value '" + value + "' is given twice");
  return axis;
}

std::vector<SweepCell> SweepCells(const std::vector<SweepAxis>& axes) {
  std::set<std::string> keys;
  double total = 1;
  for (const SweepAxis& axis : axes) {
    if (!keys.insert(axis.key).second)
      throw InputError("dynav", "--vary gives the key " + axis.key + " twice; give all its values in one --vary");
    total *= static_cast<double>(axis.values.size());
  }
  if (total > static_cast<double>(kMaxSweepCells))
    throw InputError("dynav", "the --vary grid has " + FormatValue(total) + " cells, more than the " +
                                  std::to_string(kMaxSweepCells) + " allowed");
  std::vector<SweepCell> cells(1);
  for (const SweepAxis& axis : axes) {
    std::vector<SweepCell> next;
    for (const SweepCell& cell : cells)
      for (const std::string& value : axis.values) {
        SweepCell c = cell;
        c.values.push_back(value);
        c.overrides.push_back({axis.key, value, "--vary"});
        c.folder += (c.folder.empty() ? "" : "_") + axis.key + "=" + FolderSafe(value);
        next.push_back(std::move(c));
      }
    cells = std::move(next);
  }
  std::set<std::string> folders;
  for (const SweepCell& cell : cells)
    if (!folders.insert(cell.folder).second)
      throw InputError("dynav", "two --vary cells would share the folder " + cell.folder +
                                    " (values that differ only in '/' or spaces)");
  return axes.empty() ? std::vector<SweepCell>{} : cells;
}

}  // namespace dynav::cli
