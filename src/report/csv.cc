#include "report/csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "dynav/input_error.h"

namespace dynav::report {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

CsvRow::CsvRow(const std::string& file, int line, const std::vector<std::string>& header,
               const std::string& text)
    : file_(file), line_(line), header_(header) {
  size_t i = 0;
  while (true) {
    columns_.push_back(static_cast<int>(i) + 1);
    std::string field;
    if (i < text.size() && text[i] == '"') {
      for (++i;; ++i) {
        if (i >= text.size())
          throw InputError(file_, line_, columns_.back(), "unterminated quoted field");
        if (text[i] == '"' && i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else if (text[i] == '"') {
          ++i;
          break;
        } else {
          field += text[i];
        }
      }
      if (i < text.size() && text[i] != ',')
        throw InputError(file_, line_, static_cast<int>(i) + 1, "text after a quoted field");
    } else {
      const size_t end = text.find(',', i);
      field = text.substr(i, end == std::string::npos ? std::string::npos : end - i);
      i = end == std::string::npos ? text.size() : end;
    }
    fields_.push_back(field);
    if (i >= text.size()) break;
    ++i;  // the comma
  }
  if (fields_.size() != header_.size()) {
    throw InputError(file_, line_, 1,
                     "expected " + std::to_string(header_.size()) + " fields, found " +
                         std::to_string(fields_.size()));
  }
}

const std::string& CsvRow::Text(size_t index) const { return fields_.at(index); }

void CsvRow::Fail(size_t index, const std::string& message) const {
  throw InputError(
      file_, line_, columns_.at(index),
      "column '" + header_.at(index) + "': " + message + ", got '" + fields_.at(index) + "'");
}

std::int64_t CsvRow::Int(size_t index, std::int64_t min_value, std::int64_t max_value) const {
  const std::string& text = Text(index);
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || value < min_value || value > max_value)
    Fail(index, "expected an integer in [" + std::to_string(min_value) + ", " +
                    std::to_string(max_value) + "]");
  return value;
}

std::uint64_t CsvRow::UInt64(size_t index) const {
  const std::string& text = Text(index);
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
    Fail(index, "expected an unsigned 64-bit integer");
  return value;
}

double CsvRow::Double(size_t index) const {
  const std::string& text = Text(index);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || std::isnan(value)) Fail(index, "expected a number");
  return value;
}

std::vector<std::string> CsvDataLines(const std::string& text, const std::string& file,
                                      const std::string& header) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    start = end + 1;
  }
  if (lines.empty() || lines[0] != header)
    throw InputError(file, 1, 1, "expected the header '" + header + "'");
  lines.erase(lines.begin());
  return lines;
}

}  // namespace dynav::report
