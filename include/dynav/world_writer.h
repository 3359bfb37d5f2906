// Writing a WorldDef back as a world file: the "world as run" that every
// output folder keeps (docs/PROVENANCE.md).
#pragma once

#include <string>
#include <vector>

#include "dynav/world_def.h"

namespace dynav {

// One key of a world file and its value as YAML text, e.g.
// {{"obstacles", "count"}, "5"}. A listed obstacle is one field whose last
// path element is its index, e.g. {"obstacles", "list", "3"}.
struct WorldField {
  std::vector<std::string> path;
  std::string value;
  bool sequence_item = false;  // an element of the sequence named by path minus its last element
};

// Every key of world, defaults spelled out, in file order. Doubles are
// written in their shortest exact form, so reading them back gives the same
// bits. The map is named by arena.map_path as stored.
std::vector<WorldField> WorldFields(const WorldDef& world);

// The world file of WorldFields: LoadWorld of this text (with the map where
// arena.map_path says) gives a world that runs exactly as world does.
std::string FormatWorldYaml(const WorldDef& world);

// "obstacles.count", "planners.B.influence_radius".
std::string FieldName(const WorldField& field);

// The first key whose value differs between a and b, as {name, value in a,
// value in b} (a missing key has the value "(none)"); the map's cells count
// as the key "arena.map (its cells)". Empty name when the worlds run alike.
struct FieldDifference {
  std::string name;
  std::string a;
  std::string b;
};
FieldDifference FirstDifference(const WorldDef& a, const WorldDef& b);

// The world as one command runs it: only the given planners (in the world's
// order) and the reference rows of those; map_file replaces arena.map_path
// when the world has a map (the copy kept beside the outputs).
WorldDef WorldAsRun(const WorldDef& world, const std::vector<PlannerDef>& planners,
                    const std::string& map_file);

}  // namespace dynav
