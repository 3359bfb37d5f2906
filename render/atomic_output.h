// A file that appears complete or not at all: bytes go to PATH.tmp-XXXXXX in
// the same folder, and Commit() renames it onto PATH. Destroyed without
// Commit(), it removes the temporary file.
#pragma once

#include <cstdio>
#include <string>

namespace dynav {

class AtomicOutput {
 public:
  // Creates the temporary file; throws RenderError when it cannot.
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  std::FILE* file() const { return file_; }
  const std::string& path() const { return path_; }

  // Flushes, closes and renames onto path(); throws RenderError on failure
  // (and then removes the temporary file).
  void Commit();

 private:
  void Discard();

  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
};

}  // namespace dynav
