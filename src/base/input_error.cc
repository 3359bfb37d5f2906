#include "dynav/input_error.h"

namespace dynav {
namespace {

std::string FormatInputError(const std::string& file, int line, int column,
                             const std::string& message) {
  std::string where = file;
  if (line > 0) {
    where += ":" + std::to_string(line);
    if (column > 0) where += ":" + std::to_string(column);
  }
  return where + ": error: " + message;
}

}  // namespace

InputError::InputError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(FormatInputError(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

}  // namespace dynav
