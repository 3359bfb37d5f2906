// Writing output so that a reader never sees a half-written file.
#pragma once

#include <string>
#include <vector>

namespace dynav {

// Writes content to path through a temporary file in the same folder
// (write, fsync, rename), so path holds either its old content or all of the
// new. On failure the temporary is removed and std::runtime_error names the
// path and the system's reason.
void WriteFileAtomic(const std::string& path, const std::string& content);

// A file to write, named relative to its output folder.
struct NamedFile {
  std::string name;
  std::string content;
};

// Writes every file into folder (created when missing) so that either all of
// them appear or none: all temporaries are written and synced before the
// first rename. Throws std::runtime_error like WriteFileAtomic.
void WriteFilesAtomic(const std::string& folder, const std::vector<NamedFile>& files);

}  // namespace dynav
