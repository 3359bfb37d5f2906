// Bad user input: one message that names the file, line and column.
#pragma once

#include <stdexcept>
#include <string>

namespace dynav {

// Thrown for expected failures caused by the user's input (malformed world or
// map, out-of-range value, bad command line). The command line prints what()
// and exits with status 2. Broken internal invariants are asserts instead.
class InputError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means "not known" and is left out.
  InputError(std::string file, int line, int column, const std::string& message);
  InputError(std::string file, const std::string& message)
      : InputError(std::move(file), 0, 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

}  // namespace dynav
