#include "world/world_overrides.h"

#include <sstream>

#include "dynav/input_error.h"
#include "world/yaml_message.h"

namespace dynav::yaml {
namespace {

std::vector<std::string> SplitKey(const WorldOverride& override, const std::string& file) {
  std::vector<std::string> parts;
  std::stringstream in(override.key);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  if (override.key.empty() || override.key.back() == '.') parts.push_back("");
  for (const std::string& part : parts)
    if (part.empty())
      throw InputError(file, "the key " + Quote(override.key) + " from " + override.origin +
                                 " has an empty part; give a dotted world key such as obstacles.count");
  return parts;
}

// The key's node within map, or an undefined node (yaml-cpp's operator[] on
// a const node does not insert).
YAML::Node Child(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

Where KeyWhere(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.Scalar() == key) return WhereOf(it->first);
  return {};
}

}  // namespace

std::vector<Where> ApplyOverrides(YAML::Node document, const std::vector<WorldOverride>& overrides,
                                  const std::string& file) {
  std::vector<Where> places;
  for (const WorldOverride& override : overrides) {
    const std::vector<std::string> parts = SplitKey(override, file);
    YAML::Node map = document;
    Where near = WhereOf(document);
    std::string path;
    for (size_t i = 0; i < parts.size(); ++i) {
      const std::string& key = parts[i];
      const Where key_where = KeyWhere(map, key);
      if (key_where.line > 0) near = key_where;
      path += (path.empty() ? "" : ".") + key;
      if (i + 1 == parts.size()) {
        // A scalar node with no mark: the loader then reports at the key.
        map[key] = YAML::Node(override.value);
        break;
      }
      YAML::Node child = Child(map, key);
      if (!child.IsDefined() || child.IsNull()) {
        map[key] = YAML::Node(YAML::NodeType::Map);
        child = map[key];
      } else if (!child.IsMap()) {
        throw InputError(file, near.line, near.column,
                         path + " is not a map, so " + override.origin + " cannot set " +
                             Quote(override.key) + " (" + override.key + "=" + override.value + ")");
      }
      map.reset(child);  // rebinds; operator= would overwrite the map's contents
    }
    places.push_back(near);
  }
  return places;
}

std::string DescribeOverrides(const std::vector<WorldOverride>& overrides) {
  std::string text;
  for (const WorldOverride& o : overrides) text += (text.empty() ? "" : ", ") + o.key + "=" + o.value;
  return "(" + text + " from " + (overrides.empty() ? "" : overrides.front().origin) + ")";
}

}  // namespace dynav::yaml
