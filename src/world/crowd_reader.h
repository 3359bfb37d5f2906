// obstacles.crowd of a world file: the agents' scenario, goals and steering
// models (docs/WORLD_FORMAT.md, "`obstacles.crowd`").
#pragma once

#include "dynav/world_def.h"
#include "world/yaml_value.h"

namespace dynav {

// Reads obstacles.crowd (value) into world->obstacles.crowd, every key
// checked at its place; world->obstacles' own keys are read already.
// obstacles (the parent map) is where a missing crowd's errors point.
void ReadCrowd(const yaml::Value* value, const yaml::Value& obstacles, WorldDef* world);

}  // namespace dynav
