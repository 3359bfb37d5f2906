// Reading and writing the simple CSV of runs.csv and timings.csv.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dynav::report {

// Quotes a field only when it holds a comma, quote or line break (RFC 4180).
std::string CsvField(const std::string& text);

// One data row of a CSV file with typed, checked access to its fields; every
// error is an InputError at FILE:LINE:COL naming the column.
class CsvRow {
 public:
  CsvRow(const std::string& file, int line, const std::vector<std::string>& header,
         const std::string& text);

  int line() const { return line_; }
  const std::string& Text(size_t index) const;
  std::int64_t Int(size_t index, std::int64_t min_value, std::int64_t max_value) const;
  std::uint64_t UInt64(size_t index) const;
  // Any double strtod reads, "inf" included, but never nan.
  double Double(size_t index) const;
  [[noreturn]] void Fail(size_t index, const std::string& message) const;

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string>& header_;
  std::vector<std::string> fields_;
  std::vector<int> columns_;  // 1-based column where each field starts
};

// Splits text into lines; checks that the first is exactly `header` and
// returns the others (line 2 onwards), a final empty line dropped.
std::vector<std::string> CsvDataLines(const std::string& text, const std::string& file,
                                      const std::string& header);

}  // namespace dynav::report
