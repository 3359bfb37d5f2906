// Small helpers shared by the line-based input readers (MovingAI maps and
// scenarios): whole-file reads, line splitting and strict number parsing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dynav {

// The file's bytes. Throws InputError(path, ...) when it cannot be read, is
// not a regular file (a FIFO would block, a device never end), or is longer
// than max_bytes (0: no limit).
std::string ReadTextFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes = 0);

// Length of the UTF-8 sequence starting at text[i], or 0 when it is not
// valid UTF-8 (overlong forms, surrogates and values past U+10FFFF included).
size_t Utf8Length(std::string_view text, size_t i);

// Lines split at '\n', with a trailing '\r' dropped (files saved on Windows).
// A final newline does not start another line.
std::vector<std::string> SplitLines(const std::string& text);

// True when s is whitespace only.
bool IsBlank(std::string_view s);

// Whole-string parses: no sign games, no trailing text, no overflow.
bool ParseInt(std::string_view s, int* out);
bool ParseDouble(std::string_view s, double* out);

}  // namespace dynav
