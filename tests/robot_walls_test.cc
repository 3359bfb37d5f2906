// The robot's walls, checked from the outside: worlds on the shipped maps at
// robot speeds 1 to 3 and radii 0.5 and 0.8 are run with --trace, and this
// file, reading only trace.csv, runs.csv and the .map file, samples every
// tick's robot segment densely against every static cell and the border. No
// tick that did not end in a crash may show the disk overlapping static
// geometry, and a crash tick whose disk meets it before the crash instant
// must be reported as a static hit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "trace_reader.h"

namespace dynav {
namespace {

// A MovingAI map read here, independently of src/world: blocked[y][x] with
// y up (the file's first row is the top).
struct Map {
  int width = 0, height = 0;
  std::vector<std::vector<bool>> blocked;
};

Map ReadMap(const std::string& path) {
  std::ifstream in(path);
  Map map;
  std::string word;
  in >> word >> word;  // type octile
  in >> word >> map.height >> word >> map.width >> word;  // height H width W map
  map.blocked.assign(map.height, std::vector<bool>(map.width, false));
  for (int row = 0; row < map.height; ++row) {
    std::string line;
    in >> line;
    for (int x = 0; x < map.width; ++x) {
      const char c = line.at(x);
      map.blocked[map.height - 1 - row][x] = c == '@' || c == 'O' || c == 'T' || c == 'W';
    }
  }
  return map;
}

// How deep the disk (cx, cy, r) reaches into static geometry: the largest
// r - distance to a blocked cell's square, and how far it sticks out of the
// arena. Brute force over every blocked cell.
double Depth(const Map& map, double cx, double cy, double r) {
  double depth = std::max({r - cx, r - cy, cx + r - map.width, cy + r - map.height});
  for (int y = 0; y < map.height; ++y) {
    if (y > cy + r + 1 || y + 1 < cy - r - 1) continue;  // too far to matter
    for (int x = 0; x < map.width; ++x) {
      if (!map.blocked[y][x] || x > cx + r + 1 || x + 1 < cx - r - 1) continue;
      const double dx = std::max({x - cx, 0.0, cx - (x + 1)});
      const double dy = std::max({y - cy, 0.0, cy - (y + 1)});
      depth = std::max(depth, r - std::hypot(dx, dy));
    }
  }
  return depth;
}

struct Config {
  const char* world;
  int speed;
  double radius;
};

// Starts and goals whose radius-0.8 disk fits (the worlds' own cells are
// chosen for radius 0.5): cells whose 3 x 3 neighbourhood is free.
struct Ends {
  const char* world;
  const char* robot_ends;
};
const Ends kWideEnds[] = {
    {"maps-den312d", "start: [6, 70], goal: [50, 8]"},
    {"maps-room-64-64-8", "start: [4, 59], goal: [60, 4]"},
    {"maps-random-64-64-10", "start: [2, 3], goal: [62, 62]"},
};

std::string WorldText(const Config& c) {
  std::string text = testing::ReadFile(std::string(DYNAV_SOURCE_DIR) + "/worlds/" + c.world + ".yaml");
  std::string ends;
  for (const Ends& e : kWideEnds)
    if (std::string(e.world) == c.world) ends = e.robot_ends;
  char robot[160];
  std::snprintf(robot, sizeof robot, "robot: {%s, max_speed: %d, radius: %g}", ends.c_str(), c.speed, c.radius);
  text = std::regex_replace(text, std::regex("robot: \\{[^}]*\\}"), robot);
  text = std::regex_replace(text, std::regex("map: maps/"), std::string("map: ") + DYNAV_SOURCE_DIR + "/worlds/maps/");
  return text;
}

// Under AddressSanitizer (about 4 times slower) the fastest robot alone,
// whose moves are the ones that used to cut corners: the Release suite runs
// every speed.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kRobotSpeeds[] = {3};
#else
constexpr int kRobotSpeeds[] = {1, 2, 3};
#endif

TEST(RobotWallsTest, NoTickOverlapsStaticGeometryAndEveryContactIsACrash) {
  int ticks_checked = 0, worst_case_moves = 0, static_crashes = 0;
  double closest = INFINITY;
  for (const char* world : {"maps-den312d", "maps-room-64-64-8", "maps-random-64-64-10"}) {
    const std::string map_name = std::regex_replace(world, std::regex("^maps-"), "");
    const Map map = ReadMap(std::string(DYNAV_SOURCE_DIR) + "/worlds/maps/" + map_name + ".map");
    for (const int speed : kRobotSpeeds) {
      for (const double radius : {0.5, 0.8}) {
        const Config config{world, speed, radius};
        const auto out = testing::FreshTempDir("walls-" + map_name);
        const auto world_file = out / "world.yaml";
        std::ofstream(world_file) << WorldText(config);
        const auto r = testing::RunDynav("run '" + world_file.string() + "' --runs 1 --trace --quiet --out '" +
                                         out.string() + "'");
        ASSERT_EQ(r.status, 0) << world << " " << speed << " " << radius << ": " << r.err;
        const auto runs = testing::ParseCsv(testing::ReadFile(out / world / "runs.csv"));
        ASSERT_EQ(runs.at(0).at(13), "hit");
        // (planner, run) -> (crash tick or -1, crash fraction, hit)
        std::map<std::pair<std::string, int>, std::tuple<int, double, std::string>> ends;
        for (size_t i = 1; i < runs.size(); ++i) {
          const auto& row = runs[i];
          const bool crashed = row.at(4) == "crashed";
          const double crash_time = std::stod(row.at(11));
          const std::string hit = row.at(13);
          EXPECT_EQ(crashed, !hit.empty());
          static_crashes += hit == "static";
          ends[{row[1], std::stoi(row[2])}] = {crashed ? std::stoi(row.at(8)) - 1 : -1,
                                               crash_time - std::floor(crash_time), hit};
        }
        const testing::Trace trace = testing::ParseTrace(testing::ReadFile(out / world / "trace.csv"));
        for (const auto& [key, ticks] : trace) {
          const auto [crash_tick, crash_fraction, hit] = ends.at(key);
          for (const auto& [tick, substeps] : ticks) {
            const testing::TraceBody& a = substeps.begin()->second[0];
            const testing::TraceBody& b = substeps.rbegin()->second[0];
            // The robot moves in a straight line over the tick: sample it
            // every 1/64 of a cell or finer.
            const int samples = 64 * (1 + static_cast<int>(std::hypot(b.x - a.x, b.y - a.y)));
            double first_contact = 2.0;
            for (int k = 0; k <= samples; ++k) {
              const double t = double(k) / samples;
              const double depth = Depth(map, a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), radius);
              closest = std::min(closest, -depth);
              if (depth > 1e-9 && first_contact > 1.0) first_contact = t;
            }
            worst_case_moves += std::abs(b.x - a.x) > 1.5 && std::abs(b.y - a.y) > 0.5;
            ++ticks_checked;
            if (tick != crash_tick) {
              EXPECT_GT(first_contact, 1.0) << world << " v " << speed << " r " << radius << " "
                                            << key.first << " run " << key.second << " tick " << tick;
            } else if (first_contact < crash_fraction - 1.0 / samples) {
              EXPECT_EQ(hit, "static") << world << " " << key.first << " run " << key.second;
            }
          }
        }
      }
    }
  }
  std::printf("%d ticks checked, %d knight-like moves, %d static crashes; closest approach to static geometry %.4g\n",
              ticks_checked, worst_case_moves, static_crashes, closest);
  EXPECT_GT(ticks_checked, 1000);
  EXPECT_GT(worst_case_moves, 30);  // the moves that used to cut corners were made
}

}  // namespace
}  // namespace dynav
