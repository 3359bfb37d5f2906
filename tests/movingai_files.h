// The project's copies of the MovingAI benchmark files, for tests.
#pragma once

#include <string>

namespace dynav::testing {

struct MovingAiFiles {
  const char* map;   // under worlds/maps/, without .map
  const char* scen;  // under tests/data/movingai/
  int instances;
};

inline constexpr MovingAiFiles kMovingAiFiles[] = {
    {"arena", "arena.map.scen", 160},
    {"random-64-64-10", "random-64-64-10-random-1.scen", 1000},
    {"room-64-64-8", "room-64-64-8-random-1.scen", 1000},
    {"den312d", "den312d-random-1.scen", 1000},
    {"maze-128-128-2", "maze-128-128-2-random-1.scen", 1000},
    {"Berlin_1_256", "Berlin_1_256-random-1.scen", 1000},
    {"brc202d", "brc202d-random-1.scen", 1000}};

inline std::string MovingAiMapPath(const MovingAiFiles& f) {
  return std::string(DYNAV_SOURCE_DIR) + "/worlds/maps/" + f.map + ".map";
}
inline std::string MovingAiScenPath(const MovingAiFiles& f) {
  return std::string(DYNAV_SOURCE_DIR) + "/tests/data/movingai/" + f.scen;
}

}  // namespace dynav::testing
