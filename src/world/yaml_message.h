// Text for error messages: did-you-mean suggestions, quoting, lists.
#pragma once

#include <string>
#include <vector>

#include "dynav/geometry.h"

namespace dynav::yaml {

// Edit distance with adjacent transpositions (optimal string alignment), so
// "raduis" is one edit from "radius".
int EditDistance(const std::string& a, const std::string& b);

// The candidate nearest to word, or "" when none is close enough to be a
// plausible typo. A case-only difference always counts as close; words of
// one or two letters match nothing else (every such pair is one edit apart).
std::string Suggest(const std::string& word, const std::vector<std::string>& candidates);

// text in single quotes, shortened and with control characters escaped, so
// that a message stays on one line whatever the file holds.
std::string Quote(const std::string& text);

// A real number as a person would write it: 2, 0.5, 1e+06.
std::string FormatNumber(double x);

// "[x, y]": a grid cell as world files write it.
std::string CellText(Cell cell);

// "a, b, c": for messages that list what is allowed.
std::string JoinNames(const std::vector<std::string>& names, const char* separator = ", ");

}  // namespace dynav::yaml
