#include "atomic_output.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "dynav/render.h"

namespace dynav {
namespace {

std::string SystemError(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

// The mode a plain fopen() would give: 0666 less the umask (mkstemp uses 0600).
mode_t DefaultFileMode() {
  const mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

}  // namespace

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)) {
  std::vector<char> name(path_.begin(), path_.end());
  const char kSuffix[] = ".tmp-XXXXXX";
  name.insert(name.end(), kSuffix, kSuffix + sizeof(kSuffix));  // with the NUL
  const int fd = mkstemp(name.data());
  if (fd < 0) throw RenderError(SystemError("create", path_));
  temp_path_ = name.data();
  file_ = fdopen(fd, "wb");
  if (file_ == nullptr) {
    const std::string message = SystemError("open", temp_path_);
    close(fd);
    std::remove(temp_path_.c_str());
    throw RenderError(message);
  }
}

AtomicOutput::~AtomicOutput() { Discard(); }

void AtomicOutput::Commit() {
  std::FILE* file = file_;
  file_ = nullptr;
  const bool written = std::fflush(file) == 0 && std::ferror(file) == 0;
  const std::string write_error = written ? "" : SystemError("write", path_);
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(temp_path_.c_str());
    throw RenderError(written ? SystemError("close", path_) : write_error);
  }
  if (chmod(temp_path_.c_str(), DefaultFileMode()) != 0 ||
      std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string message = SystemError("move into place", path_);
    std::remove(temp_path_.c_str());
    throw RenderError(message);
  }
  temp_path_.clear();
}

void AtomicOutput::Discard() {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!temp_path_.empty()) {
    std::remove(temp_path_.c_str());
    temp_path_.clear();
  }
}

}  // namespace dynav
