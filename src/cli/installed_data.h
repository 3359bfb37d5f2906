// Files that `cmake --install` puts under PREFIX/share/dynav (the paper
// worlds, the plotting script), found from the running dynav's own place,
// so that an installed dynav works from any folder.
#pragma once

#include <string>

namespace dynav::cli {

// PREFIX/share/dynav/relative for the dynav at PREFIX/bin/dynav.
std::string InstalledDataPath(const std::string& relative);

}  // namespace dynav::cli
