// Which dynav this is: baked in at build time (cmake/build_info.cmake).
#pragma once

namespace dynav {

// The project version from CMakeLists.txt, e.g. "0.1.0".
const char* DynavVersion();
// `git describe --always --dirty --abbrev=12` of the source tree at build
// time, e.g. "375a69e1c2d4-dirty"; "unknown" outside a git checkout.
const char* DynavCommit();

}  // namespace dynav
