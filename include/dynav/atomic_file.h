// Writing output so that a reader never sees a half-written file.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace dynav {

// A file written through a temporary in the same folder: bytes go to file(),
// Commit() syncs and renames it onto the path. Destroyed uncommitted, it
// removes the temporary, so the path never holds a partial file. Errors throw
// std::runtime_error naming the path and the system's reason.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* file() const { return file_; }
  const std::string& path() const { return path_; }

  // Flushes, syncs and closes the temporary (a write error surfaces here).
  void Close();
  // Close() if not done, then renames the temporary onto path().
  void Commit();

 private:
  void Discard();

  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
};

// Writes content to path through a temporary file in the same folder
// (write, fsync, rename), so path holds either its old content or all of the
// new. On failure the temporary is removed and std::runtime_error names the
// path and the system's reason.
void WriteFileAtomic(const std::string& path, const std::string& content);

// Removes the temporaries that writers of path killed mid-write (kill -9,
// before their rename) left beside it. Only for a path that no live process
// is writing: a run's journal, as that run starts writing it.
void RemoveLeftoverTemporaries(const std::string& path);

// A file to write, named relative to its output folder.
struct NamedFile {
  std::string name;
  std::string content;
};

// Writes every file into folder (created when missing) as one OutputSet
// (src/report/output_set.h): either all of them appear or none, and a failure
// leaves every old file of the folder as it was. Throws std::runtime_error
// like WriteFileAtomic.
void WriteFilesAtomic(const std::string& folder, const std::vector<NamedFile>& files);

}  // namespace dynav
