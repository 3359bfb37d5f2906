// Reading world files (YAML) into a WorldDef.
#pragma once

#include <string>
#include <vector>

#include "dynav/world_def.h"

namespace dynav {

// Reads and validates the world file at path. Every key is checked for type
// and range; unknown keys (with a did-you-mean suggestion) and duplicate keys
// are errors. Throws InputError naming the file, line and column.
WorldDef LoadWorld(const std::string& path);

// The same, from YAML text; source_name is used in messages and for
// resolving relative map paths (its folder).
WorldDef LoadWorldFromString(const std::string& yaml_text, const std::string& source_name);

// One key of a world file set from outside the file, e.g. by
// `dynav sweep --vary obstacles.count=1,5`: key is dotted ("obstacles.count",
// "planners.B.influence_radius"), value a YAML scalar as text ("5", "0.5",
// "uniform"). origin names where it came from in messages ("--vary").
struct WorldOverride {
  std::string key;
  std::string value;
  std::string origin;
};

// LoadWorld with overrides applied to the parsed document before any key is
// read, so every check of the file applies to them. A key through a value
// that is not a map is an InputError; errors of the loaded world name the
// file's place of the replaced key (or of the nearest map the file has on
// its path) and end with the overrides, e.g.
// "(obstacles.count=abc from --vary)".
WorldDef LoadWorld(const std::string& path, const std::vector<WorldOverride>& overrides);

}  // namespace dynav
