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

// Writes content to a new temporary next to path and syncs it; returns its
// name. Removes the temporary and throws on any failure.
std::string WriteTemporary(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  std::string temp =
      (std::filesystem::path(FolderOf(path)) / ("." + target.filename().string() + ".tmp.XXXXXX"))
          .string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) ThrowSystemError("create a temporary file for", path, errno);
  int error = 0;
  // mkstemp creates 0600; outputs are meant to be shared like any file.
  if (fchmod(fd, 0644) != 0) error = errno;
  for (size_t done = 0; error == 0 && done < content.size();) {
    const ssize_t n = write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      error = errno;
    else
      done += static_cast<size_t>(n);
  }
  if (error == 0 && fsync(fd) != 0) error = errno;
  if (close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    unlink(temp.c_str());
    ThrowSystemError("write", path, error);
  }
  return temp;
}

// Makes the renames durable; best effort, as not every file system allows it.
void SyncFolder(const std::string& folder) {
  const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string temp = WriteTemporary(path, content);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    unlink(temp.c_str());
    ThrowSystemError("rename a temporary file onto", path, error);
  }
  SyncFolder(FolderOf(path));
}

void WriteFilesAtomic(const std::string& folder, const std::vector<NamedFile>& files) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + folder + "': " + ec.message());

  std::vector<std::string> targets, temps;
  try {
    for (const NamedFile& file : files) {
      targets.push_back((std::filesystem::path(folder) / file.name).string());
      temps.push_back(WriteTemporary(targets.back(), file.content));
    }
  } catch (...) {
    for (const std::string& temp : temps) unlink(temp.c_str());
    throw;
  }
  for (size_t i = 0; i < temps.size(); ++i) {
    if (std::rename(temps[i].c_str(), targets[i].c_str()) == 0) continue;
    // Undo: drop what this call already put in place and every temporary.
    const int error = errno;
    for (size_t j = 0; j < i; ++j) unlink(targets[j].c_str());
    for (size_t j = i; j < temps.size(); ++j) unlink(temps[j].c_str());
    ThrowSystemError("rename a temporary file onto", targets[i], error);
  }
  SyncFolder(folder);
}

}  // namespace dynav
