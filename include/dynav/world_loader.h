// Reading world files (YAML) into a WorldDef.
#pragma once

#include <string>

#include "dynav/world_def.h"

namespace dynav {

// Reads and validates the world file at path. Every key is checked for type
// and range; unknown keys (with a did-you-mean suggestion) and duplicate keys
// are errors. Throws InputError naming the file, line and column.
WorldDef LoadWorld(const std::string& path);

// The same, from YAML text; source_name is used in messages and for
// resolving relative map paths (its folder).
WorldDef LoadWorldFromString(const std::string& yaml_text, const std::string& source_name);

}  // namespace dynav
