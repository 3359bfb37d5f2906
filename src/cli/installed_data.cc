#include "cli/installed_data.h"

#include <filesystem>

namespace dynav::cli {

std::string InstalledDataPath(const std::string& relative) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return (self.parent_path().parent_path() / "share" / "dynav" / relative).lexically_normal().string();
}

}  // namespace dynav::cli
