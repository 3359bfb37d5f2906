#include "dynav/movingai.h"

#include <gtest/gtest.h>

#include <fstream>
#include <numeric>
#include <string>

#include "dynav/input_error.h"
#include "movingai_files.h"

namespace dynav {
namespace {

const std::string kMapsDir = std::string(DYNAV_SOURCE_DIR) + "/worlds/maps/";

// Row 0 (the top): x=1 and x=3 blocked; row 2 (the bottom): x=0 blocked.
constexpr const char* kSmallMap =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".@G@\n"
    "S..T\n"
    "W.O.\n";

int CountBlocked(const std::vector<std::uint8_t>& blocked) {
  return std::accumulate(blocked.begin(), blocked.end(), 0);
}

// The line and column of the InputError that parsing text raises.
std::pair<int, int> MapErrorAt(const std::string& text) {
  try {
    ParseMovingAiMap(text, "bad.map");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.map");
    return {e.line(), e.column()};
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {-1, -1};
}

std::pair<int, int> ScenErrorAt(const std::string& text, const MovingAiMap& map) {
  try {
    ParseMovingAiScenario(text, "bad.scen", map);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.scen");
    return {e.line(), e.column()};
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {-1, -1};
}

using At = std::pair<int, int>;

TEST(MovingAiMapTest, ParsesFileOrientation) {
  const MovingAiMap map = ParseMovingAiMap(kSmallMap, "small.map");
  EXPECT_EQ(map.width, 4);
  EXPECT_EQ(map.height, 3);
  const std::vector<std::uint8_t> expected = {0, 1, 0, 1,   // row 0
                                              0, 0, 0, 1,   // row 1
                                              1, 0, 1, 0};  // row 2
  EXPECT_EQ(map.file_blocked, expected);
  EXPECT_TRUE(map.IsBlockedInFile({1, 0}));
  EXPECT_FALSE(map.IsBlockedInFile({0, 1}));
}

TEST(MovingAiMapTest, ArenaOrientationPutsTheTopRowOnTop) {
  const MovingAiMap map = ParseMovingAiMap(kSmallMap, "small.map");
  const std::vector<std::uint8_t> expected = {1, 0, 1, 0,   // arena y 0 = file row 2
                                              0, 0, 0, 1,   // arena y 1 = file row 1
                                              0, 1, 0, 1};  // arena y 2 = file row 0
  EXPECT_EQ(map.arena_blocked, expected);
  EXPECT_EQ(map.FileToArena({1, 0}), (Cell{1, 2}));
  EXPECT_EQ(map.ArenaToFile({3, 0}), (Cell{3, 2}));
  for (int x = 0; x < map.width; ++x)
    for (int row = 0; row < map.height; ++row) {
      const Cell arena = map.FileToArena({x, row});
      EXPECT_EQ(map.arena_blocked[arena.y * map.width + arena.x], map.file_blocked[row * map.width + x]);
      EXPECT_EQ(map.ArenaToFile(arena), (Cell{x, row}));
    }
}

TEST(MovingAiMapTest, AcceptsWindowsLineEndingsAndWidthFirst) {
  const MovingAiMap map = ParseMovingAiMap("type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n.@\r\n\r\n", "crlf.map");
  EXPECT_EQ(map.width, 2);
  EXPECT_EQ(map.height, 1);
  EXPECT_EQ(map.file_blocked, (std::vector<std::uint8_t>{0, 1}));
}

TEST(MovingAiMapTest, ProjectMapsHaveTheirSizesAndBlockedCounts) {
  struct Golden {
    const char* name;
    int width, height, blocked;
  };
  // Blocked counts: the map files' @, O, T and W characters.
  const Golden goldens[] = {{"arena", 49, 49, 347},          {"random-64-64-10", 64, 64, 409},
                            {"room-64-64-8", 64, 64, 864},     {"den312d", 65, 81, 2820},
                            {"maze-128-128-2", 128, 128, 5526}, {"Berlin_1_256", 256, 256, 17996},
                            {"brc202d", 530, 481, 211779}};
  for (const Golden& g : goldens) {
    SCOPED_TRACE(g.name);
    const MovingAiMap map = LoadMovingAiMap(kMapsDir + g.name + ".map");
    EXPECT_EQ(map.width, g.width);
    EXPECT_EQ(map.height, g.height);
    EXPECT_EQ(CountBlocked(map.file_blocked), g.blocked);
    EXPECT_EQ(CountBlocked(map.arena_blocked), g.blocked);
  }
  // arena.map: the top row is all trees; row 3 opens at x=1.
  const MovingAiMap arena = LoadMovingAiMap(kMapsDir + "arena.map");
  EXPECT_TRUE(arena.IsBlockedInFile({20, 0}));
  EXPECT_TRUE(arena.arena_blocked[48 * 49 + 20]);
  EXPECT_FALSE(arena.IsBlockedInFile({1, 3}));
  EXPECT_FALSE(arena.arena_blocked[45 * 49 + 1]);
}

TEST(MovingAiMapTest, BadMapsNameTheLine) {
  const std::string header = "type octile\nheight 2\nwidth 3\nmap\n";
  EXPECT_EQ(MapErrorAt(""), At(1, 0));
  EXPECT_EQ(MapErrorAt("\n"), At(1, 0));
  EXPECT_EQ(MapErrorAt("type tile\nheight 2\nwidth 3\nmap\n...\n...\n"), At(1, 1));
  EXPECT_EQ(MapErrorAt("type octile\n"), At(2, 0));
  EXPECT_EQ(MapErrorAt("type octile\nheigth 2\nwidth 3\nmap\n...\n...\n"), At(2, 1));
  EXPECT_EQ(MapErrorAt("type octile\nheight 2\nheight 3\nmap\n...\n...\n"), At(3, 1));
  EXPECT_EQ(MapErrorAt("type octile\nheight 2\nwidth x3\nmap\n...\n...\n"), At(3, 7));
  EXPECT_EQ(MapErrorAt("type octile\nheight 0\nwidth 3\nmap\n"), At(2, 8));
  EXPECT_EQ(MapErrorAt("type octile\nheight 4097\nwidth 3\nmap\n"), At(2, 8));
  EXPECT_EQ(MapErrorAt("type octile\nheight 2\nwidth 99999999999\nmap\n"), At(3, 7));
  EXPECT_EQ(MapErrorAt("type octile\nheight 2\nwidth 3\nmapp\n...\n...\n"), At(4, 1));
  EXPECT_EQ(MapErrorAt(header + "..\n...\n"), At(5, 3));    // short row
  EXPECT_EQ(MapErrorAt(header + "...\n....\n"), At(6, 4));  // long row
  EXPECT_EQ(MapErrorAt(header + "...\n.x.\n"), At(6, 2));   // unknown character
  EXPECT_EQ(MapErrorAt(header + "... \n...\n"), At(5, 4));  // trailing space
  EXPECT_EQ(MapErrorAt(header + "...\n"), At(6, 0));        // missing row
  EXPECT_EQ(MapErrorAt(header), At(5, 0));
  EXPECT_EQ(MapErrorAt(header + "...\n...\n...\n"), At(7, 1));  // extra row
}

TEST(MovingAiMapTest, LargestSideIsAccepted) {
  std::string text = "type octile\nheight 1\nwidth 4096\nmap\n" + std::string(4096, '.') + "\n";
  EXPECT_EQ(ParseMovingAiMap(text, "wide.map").width, kMaxMovingAiSide);
}

TEST(MovingAiMapTest, UnreadableFileNamesTheFile) {
  try {
    LoadMovingAiMap("/nonexistent/x.map");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.map");
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(MovingAiScenarioTest, ParsesInstances) {
  const MovingAiMap map = ParseMovingAiMap(kSmallMap, "small.map");
  const auto instances = ParseMovingAiScenario(
      "version 1\n0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.41421356\n\n"
      "2\tsmall.map\t4\t3\t2\t1\t2\t1\t0\n",
      "small.scen", map);
  ASSERT_EQ(instances.size(), 2u);
  EXPECT_EQ(instances[0].bucket, 0);
  EXPECT_EQ(instances[0].map_name, "small.map");
  EXPECT_EQ(instances[0].start, (Cell{0, 0}));
  EXPECT_EQ(instances[0].goal, (Cell{3, 2}));
  EXPECT_DOUBLE_EQ(instances[0].optimal, 3.41421356);
  EXPECT_EQ(instances[0].line, 2);
  EXPECT_EQ(instances[1].bucket, 2);
  EXPECT_EQ(instances[1].line, 4);
}

TEST(MovingAiScenarioTest, BadInstancesNameTheLine) {
  const MovingAiMap map = ParseMovingAiMap(kSmallMap, "small.map");
  const std::string v = "version 1\n";
  const std::string ok = "0\ts.map\t4\t3\t0\t0\t3\t2\t3.5\n";
  EXPECT_EQ(ScenErrorAt("", map), At(1, 0));
  EXPECT_EQ(ScenErrorAt("version 2\n" + ok, map), At(1, 1));
  EXPECT_EQ(ScenErrorAt(v + ok + "0\ts.map\t4\t3\t0\t0\t3\t2\n", map), At(3, 0));   // 8 fields
  EXPECT_EQ(ScenErrorAt(v + "0 s.map 4 3 0 0 3 2 3.5\n", map), At(2, 0));          // spaces
  EXPECT_EQ(ScenErrorAt(v + "x\ts.map\t4\t3\t0\t0\t3\t2\t1\n", map), At(2, 1));    // bucket
  EXPECT_EQ(ScenErrorAt(v + "0\ts.map\t5\t3\t0\t0\t3\t2\t1\n", map), At(2, 9));    // width
  EXPECT_EQ(ScenErrorAt(v + "0\ts.map\t4\t3\t4\t0\t3\t2\t1\n", map), At(2, 13));   // start outside
  EXPECT_EQ(ScenErrorAt(v + "0\ts.map\t4\t3\t1\t0\t3\t2\t1\n", map), At(2, 13));   // start blocked
  EXPECT_EQ(ScenErrorAt(v + ok + "0\ts.map\t4\t3\t0\t0\t3\t1\t1\n", map), At(3, 17));  // goal blocked
  EXPECT_EQ(ScenErrorAt(v + "0\ts.map\t4\t3\t0\t0\t3\t-1\t1\n", map), At(2, 19));  // goal y
  EXPECT_EQ(ScenErrorAt(v + "0\ts.map\t4\t3\t0\t0\t3\t2\tfar\n", map), At(2, 21)); // optimal
  EXPECT_EQ(ScenErrorAt(v + "0\ts.map\t4\t3\t0\t0\t3\t2\t-1\n", map), At(2, 21));
}

TEST(MovingAiScenarioTest, ProjectScenariosLoad) {
  for (const testing::MovingAiFiles& f : testing::kMovingAiFiles) {
    SCOPED_TRACE(f.scen);
    const MovingAiMap map = LoadMovingAiMap(testing::MovingAiMapPath(f));
    EXPECT_EQ(LoadMovingAiScenario(testing::MovingAiScenPath(f), map).size(), static_cast<size_t>(f.instances));
  }
}

}  // namespace
}  // namespace dynav
