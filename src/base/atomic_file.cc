#include "dynav/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace dynav {
namespace {

[[noreturn]] void ThrowSystemError(const std::string& what, const std::string& path, int error) {
  throw std::runtime_error("cannot " + what + " '" + path + "': " + std::strerror(error));
}

std::string FolderOf(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// Makes the renames durable; best effort, as not every file system allows it.
void SyncFolder(const std::string& folder) {
  const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
}

}  // namespace

namespace {

// The name every temporary of path starts with (mkstemp's six letters follow).
std::string TemporaryPrefix(const std::string& path) {
  return "." + std::filesystem::path(path).filename().string() + ".tmp.";
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  temp_path_ = (std::filesystem::path(FolderOf(path_)) / (TemporaryPrefix(path_) + "XXXXXX")).string();
  const int fd = mkstemp(temp_path_.data());
  if (fd < 0) {
    temp_path_.clear();
    ThrowSystemError("create a temporary file for", path_, errno);
  }
  // mkstemp creates 0600; outputs are meant to be shared like any file.
  if (fchmod(fd, 0644) != 0 || (file_ = fdopen(fd, "wb")) == nullptr) {
    const int error = errno;
    close(fd);
    Discard();
    ThrowSystemError("open a temporary file for", path_, error);
  }
}

AtomicFile::~AtomicFile() { Discard(); }

void AtomicFile::Close() {
  if (file_ == nullptr) return;
  std::FILE* file = file_;
  file_ = nullptr;
  int error = 0;
  if (std::fflush(file) != 0 || std::ferror(file)) error = errno != 0 ? errno : EIO;
  if (error == 0 && fsync(fileno(file)) != 0) error = errno;
  if (std::fclose(file) != 0 && error == 0) error = errno;
  if (error != 0) {
    Discard();
    ThrowSystemError("write", path_, error);
  }
}

void AtomicFile::Commit() {
  Close();
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    Discard();
    ThrowSystemError("rename a temporary file onto", path_, error);
  }
  temp_path_.clear();
  SyncFolder(FolderOf(path_));
}

void AtomicFile::Discard() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  if (!temp_path_.empty()) unlink(temp_path_.c_str());
  temp_path_.clear();
}

namespace {

void WriteAll(AtomicFile* file, const std::string& content) {
  errno = 0;
  if (std::fwrite(content.data(), 1, content.size(), file->file()) != content.size())
    ThrowSystemError("write", file->path(), errno != 0 ? errno : EIO);
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  WriteAll(&file, content);
  file.Commit();
}

void RemoveLeftoverTemporaries(const std::string& path) {
  const std::string prefix = TemporaryPrefix(path);
  const size_t length = prefix.size() + 6;  // mkstemp's XXXXXX
  std::error_code ec;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(FolderOf(path), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() == length && name.compare(0, prefix.size(), prefix) == 0) {
      std::error_code ignored;
      std::filesystem::remove(entry.path(), ignored);
    }
  }
}

}  // namespace dynav
