// Runs the dynav binary: `scen` on the project's MovingAI files and on
// generated maps whose optima come from the test's own Dijkstra, and `plan`.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "grid_oracle.h"
#include "movingai_files.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::OracleDistances;
using testing::OracleGrid;
using testing::RunDynav;

std::string LastLine(const std::string& text) {
  const size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("dynav_scen_test_" + std::to_string(::getpid()));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(ScenCommandTest, ProjectScenariosAreAllOptimal) {
  for (const testing::MovingAiFiles& f : testing::kMovingAiFiles) {
    SCOPED_TRACE(f.scen);
    const CliResult r = RunDynav("scen " + testing::MovingAiMapPath(f) + " " + testing::MovingAiScenPath(f));
    const std::string n = std::to_string(f.instances);
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(LastLine(r.out), n + " of " + n + " optimal");
    EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "id,sx,sy,gx,gy,optimal,found,expanded,us");
  }
}

TEST(ScenCommandTest, LimitAndOctileHeuristic) {
  const testing::MovingAiFiles& brc202d = testing::kMovingAiFiles[6];
  const CliResult r = RunDynav("scen " + testing::MovingAiMapPath(brc202d) + " " +
                                   testing::MovingAiScenPath(brc202d) + " --limit 50 --heuristic octile");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(LastLine(r.out), "50 of 50 optimal");
}

// A map whose character grid is rows[y][x], y down as in the file.
struct GeneratedMap {
  int width;
  int height;
  std::vector<std::string> rows;

  OracleGrid Oracle() const {
    OracleGrid g{width, height, std::vector<std::uint8_t>(width * height, 0)};
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) g.blocked[y * width + x] = std::string("@OTW").find(rows[y][x]) != std::string::npos;
    return g;
  }
  std::string Text() const {
    std::string text = "type octile\nheight " + std::to_string(height) + "\nwidth " + std::to_string(width) + "\nmap\n";
    for (const std::string& row : rows) text += row + "\n";
    return text;
  }
};

GeneratedMap RandomMap(std::mt19937* rng, int width, int height, double density) {
  const char kFree[] = ".GS";
  const char kBlocked[] = "@OTW";
  GeneratedMap m{width, height, std::vector<std::string>(height, std::string(width, '.'))};
  std::bernoulli_distribution blocked(density);
  for (std::string& row : m.rows)
    for (char& c : row) c = blocked(*rng) ? kBlocked[(*rng)() % 4] : kFree[(*rng)() % 3];
  return m;
}

// Rooms of side room separated by one-cell walls, each wall with a random door.
GeneratedMap RoomMap(std::mt19937* rng, int width, int height, int room) {
  GeneratedMap m{width, height, std::vector<std::string>(height, std::string(width, '.'))};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (x % (room + 1) == room || y % (room + 1) == room) m.rows[y][x] = '@';
  std::uniform_int_distribution<int> offset(0, room - 1);
  std::bernoulli_distribution open(0.7);
  for (int y0 = 0; y0 < height; y0 += room + 1)
    for (int x0 = 0; x0 < width; x0 += room + 1) {
      const int right = x0 + room, below = y0 + room;
      if (right < width && y0 + room <= height && open(*rng)) m.rows[y0 + offset(*rng)][right] = '.';
      if (below < height && x0 + room <= width && open(*rng)) m.rows[below][x0 + offset(*rng)] = '.';
    }
  return m;
}

// A scenario of up to count reachable pairs with the oracle's optimal lengths.
std::string OracleScenario(std::mt19937* rng, const GeneratedMap& m, int count) {
  const OracleGrid grid = m.Oracle();
  std::ostringstream scen;
  scen << "version 1\n";
  std::uniform_int_distribution<int> cell(0, m.width * m.height - 1);
  for (int k = 0, tries = 0; k < count && tries < 50 * count; ++tries) {
    const int s = cell(*rng);
    const int g = cell(*rng);
    if (grid.blocked[s] || grid.blocked[g]) continue;
    const double optimal = OracleDistances(grid, s)[g];
    if (std::isinf(optimal)) continue;
    char length[32];
    std::snprintf(length, sizeof length, "%.8f", optimal);
    scen << k % 10 << "\tgen.map\t" << m.width << "\t" << m.height << "\t" << s % m.width << "\t"
         << s / m.width << "\t" << g % m.width << "\t" << g / m.width << "\t" << length << "\n";
    ++k;
  }
  return scen.str();
}

int CountInstances(const std::string& scen) {
  return static_cast<int>(std::count(scen.begin(), scen.end(), '\n')) - 1;
}

TEST(ScenCommandTest, GeneratedMapsMatchTheOracle) {
  std::mt19937 rng(2024);
  TempDir dir;
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE(trial);
    const int width = std::uniform_int_distribution<int>(5, 70)(rng);
    const int height = std::uniform_int_distribution<int>(5, 70)(rng);
    const GeneratedMap m = trial % 2 ? RoomMap(&rng, width, height, std::uniform_int_distribution<int>(2, 8)(rng))
                                     : RandomMap(&rng, width, height, std::uniform_real_distribution<double>(0.0, 0.4)(rng));
    const std::string scen = OracleScenario(&rng, m, 25);
    WriteFile(dir.File("gen.map"), m.Text());
    WriteFile(dir.File("gen.scen"), scen);
    for (const char* heuristic : {"euclidean", "octile"}) {
      const CliResult r = RunDynav("scen " + dir.File("gen.map") + " " + dir.File("gen.scen") + " --heuristic " + heuristic);
      const std::string n = std::to_string(CountInstances(scen));
      EXPECT_EQ(r.status, 0) << heuristic;
      EXPECT_EQ(LastLine(r.out), n + " of " + n + " optimal") << heuristic;
    }
  }
}

TEST(ScenCommandTest, WrongOptimumExitsOne) {
  TempDir dir;
  WriteFile(dir.File("open.map"), "type octile\nheight 3\nwidth 3\nmap\n...\n...\n...\n");
  WriteFile(dir.File("open.scen"), "version 1\n0\topen.map\t3\t3\t0\t0\t2\t2\t2.8284\n0\topen.map\t3\t3\t0\t0\t2\t0\t2.5\n");
  const CliResult r = RunDynav("scen " + dir.File("open.map") + " " + dir.File("open.scen"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(LastLine(r.out), "1 of 2 optimal");
}

TEST(ScenCommandTest, BadInputExitsTwo) {
  TempDir dir;
  WriteFile(dir.File("bad.map"), "type octile\nheight 3\nwidth 3\nmap\n...\n..\n...\n");
  EXPECT_EQ(RunDynav("scen " + dir.File("bad.map") + " " + dir.File("none.scen")).status, 2);
  EXPECT_EQ(RunDynav("scen only-one-file.map").status, 2);
  EXPECT_EQ(RunDynav("scen --help").status, 0);
  EXPECT_EQ(RunDynav("plan --help").status, 0);
}

TEST(PlanCommandTest, PrintsLengthAndAValidPath) {
  TempDir dir;
  WriteFile(dir.File("wall.map"), "type octile\nheight 4\nwidth 5\nmap\n.....\n.@@@.\n...@.\n.....\n");
  const CliResult r = RunDynav("plan " + dir.File("wall.map") + " --from 2,2 --to 4,0");
  EXPECT_EQ(r.status, 0);
  // Below and around the wall's right end; every diagonal there would cut a
  // corner of the wall, so the only shortest path is six straight moves.
  EXPECT_NE(r.out.find("length: 6.00000000\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("path: 2,2 2,3 3,3 4,3 4,2 4,1 4,0\n"), std::string::npos) << r.out;
  EXPECT_EQ(RunDynav("plan " + dir.File("wall.map") + " --from 1,1 --to 4,0").status, 2);  // blocked start
  EXPECT_EQ(RunDynav("plan " + dir.File("wall.map") + " --from 2,2").status, 2);
  EXPECT_EQ(RunDynav("plan " + dir.File("wall.map") + " --from 2,2 --to 4,0 --heuristic manhattan").status, 2);
}

}  // namespace
}  // namespace dynav
