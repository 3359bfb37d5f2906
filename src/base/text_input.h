// Small helpers shared by the line-based input readers (MovingAI maps and
// scenarios): whole-file reads, line splitting and strict number parsing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dynav {

// The file's bytes. Throws InputError(path, ...) when it cannot be read.
std::string ReadTextFile(const std::string& path, const std::string& what);

// Lines split at '\n', with a trailing '\r' dropped (files saved on Windows).
// A final newline does not start another line.
std::vector<std::string> SplitLines(const std::string& text);

// True when s is whitespace only.
bool IsBlank(std::string_view s);

// Whole-string parses: no sign games, no trailing text, no overflow.
bool ParseInt(std::string_view s, int* out);
bool ParseDouble(std::string_view s, double* out);

}  // namespace dynav
