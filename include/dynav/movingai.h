// MovingAI grid benchmarks: `.map` files and `.scen` scenario files
// (Sturtevant 2012; format in worlds/maps/README.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynav/geometry.h"

namespace dynav {

// Largest width or height a map may have (a 4096 x 4096 map is 16 MiB of
// cells; larger sizes are far more likely a corrupt header than a real map).
constexpr int kMaxMovingAiSide = 4096;
// A map file of the largest size with CRLF line ends and a generous header
// fits; anything longer is not a map (e.g. /dev/urandom copied by mistake).
constexpr std::uintmax_t kMaxMovingAiFileBytes = 4096u * 4098u + 4096u;

// A map read once, then read-only. File coordinates have y down (row 0 is the
// file's first map row); arena coordinates have y up, and the map's top row is
// the arena's top row: arena y = height - 1 - file row.
struct MovingAiMap {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> file_blocked;   // file_blocked[row * width + x]
  std::vector<std::uint8_t> arena_blocked;  // arena_blocked[y * width + x]

  bool Contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  bool IsBlockedInFile(Cell file_cell) const {
    return file_blocked[static_cast<size_t>(file_cell.y) * width + file_cell.x] != 0;
  }
  // The flip is its own inverse, so one function maps both ways.
  Cell FileToArena(Cell file_cell) const { return Cell{file_cell.x, height - 1 - file_cell.y}; }
  Cell ArenaToFile(Cell arena_cell) const { return FileToArena(arena_cell); }
};

// Reads a `.map` file. Throws InputError naming the file, the 1-based line
// and, for a bad character, its column.
MovingAiMap LoadMovingAiMap(const std::string& path);
// The same from text; source_name appears in error messages.
MovingAiMap ParseMovingAiMap(const std::string& text, const std::string& source_name);

// One instance of a scenario file, in file coordinates.
struct MovingAiInstance {
  int bucket = 0;
  std::string map_name;  // as written in the file
  Cell start;
  Cell goal;
  double optimal = 0.0;  // optimal length, no corner cutting
  int line = 0;          // 1-based line in the scenario file
};

// Reads a `.scen` file (version 1) for map. Throws InputError at the line of
// a malformed instance, a size that differs from the map's, or a start or
// goal that is outside the map or blocked.
std::vector<MovingAiInstance> LoadMovingAiScenario(const std::string& path, const MovingAiMap& map);
std::vector<MovingAiInstance> ParseMovingAiScenario(const std::string& text,
                                                    const std::string& source_name,
                                                    const MovingAiMap& map);

}  // namespace dynav
