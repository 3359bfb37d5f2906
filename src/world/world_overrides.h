// Setting dotted keys of a parsed world document from outside the file
// (dynav sweep --vary).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "dynav/world_loader.h"
#include "world/yaml_value.h"

namespace dynav::yaml {

// Sets each override's key in document (a map; maps missing on the key's
// path are created) to its value as a plain scalar. Returns, per override,
// the file's place nearest to it: the replaced key's, or that of the deepest
// map of the file on the key's path. Throws InputError (naming file) for an
// empty key part or a path through a value that is not a map.
std::vector<Where> ApplyOverrides(YAML::Node document, const std::vector<WorldOverride>& overrides,
                                  const std::string& file);

// "(obstacles.count=abc, obstacles.max_speed=2 from --vary)".
std::string DescribeOverrides(const std::vector<WorldOverride>& overrides);

}  // namespace dynav::yaml
