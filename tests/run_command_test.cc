// `dynav run` end to end: outputs, --trace checked by an independent
// recomputation, --jobs and --shard invariance, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "cli_runner.h"
#include "trace_reader.h"

namespace dynav {
namespace {

using testing::FreshTempDir;
using testing::ParseCsv;
using testing::ParseTrace;
using testing::ReadFile;
using testing::RunDynav;
using testing::Trace;
using testing::TraceBody;

// Smallest centre distance minus contact distance of two linear motions over
// t in [0, 1], by golden-section search on the convex squared distance (a
// method independent of the simulator's closed form).
double MinGap(const TraceBody& a0, const TraceBody& a1, const TraceBody& b0, const TraceBody& b1) {
  auto dist2 = [&](double t) {
    const double dx = (a0.x + t * (a1.x - a0.x)) - (b0.x + t * (b1.x - b0.x));
    const double dy = (a0.y + t * (a1.y - a0.y)) - (b0.y + t * (b1.y - b0.y));
    return dx * dx + dy * dy;
  };
  double lo = 0.0, hi = 1.0;
  const double phi = 0.6180339887498949;
  for (int k = 0; k < 100; ++k) {
    const double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo);
    if (dist2(m1) < dist2(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  const double best = std::min({dist2(0.0), dist2(1.0), dist2(0.5 * (lo + hi))});
  return std::sqrt(best) - (a0.radius + b0.radius);
}

TEST(RunCommandTest, CrashedColumnMatchesAnIndependentRecomputationFromTheTrace) {
  const auto out = FreshTempDir("trace");
  // Table II: obstacles twice as fast as the robot, so crashes are common.
  const auto r = RunDynav("run worlds/paper/table2-fast-obstacles.yaml --runs 12 --trace --quiet --out '" +
                          out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto runs = ParseCsv(ReadFile(out / "table2-fast-obstacles" / "runs.csv"));
  const Trace trace = ParseTrace(ReadFile(out / "table2-fast-obstacles" / "trace.csv"));
  ASSERT_EQ(runs[0][5], "crashed");
  ASSERT_EQ(runs[0][8], "ticks");
  int crashes = 0;
  for (size_t i = 1; i < runs.size(); ++i) {
    const std::string planner = runs[i][1];
    const int run = std::stoi(runs[i][2]);
    const int crashed = std::stoi(runs[i][5]);
    const int ticks = std::stoi(runs[i][8]);
    const auto& ticks_of_run = trace.at({planner, run});
    ASSERT_EQ(static_cast<int>(ticks_of_run.size()), ticks);
    double min_gap = 1e9;
    int first_overlap_tick = -1;
    for (const auto& [tick, substeps] : ticks_of_run) {
      for (auto it = std::next(substeps.begin()); it != substeps.end(); ++it) {
        const auto& before = std::prev(it)->second;
        const auto& after = it->second;
        for (size_t o = 1; o < after.size(); ++o) {
          const double gap = MinGap(before[0], after[0], before[o], after[o]);
          min_gap = std::min(min_gap, gap);
          if (gap < -1e-9 && first_overlap_tick < 0) first_overlap_tick = tick;
        }
      }
    }
    crashes += crashed;
    EXPECT_EQ(crashed, first_overlap_tick >= 0 ? 1 : 0) << planner << " run " << run << " gap " << min_gap;
    if (crashed) EXPECT_EQ(first_overlap_tick, ticks - 1) << planner << " run " << run;
    else EXPECT_NEAR(std::stod(runs[i][10]), min_gap, 1e-6) << planner << " run " << run;
  }
  EXPECT_GT(crashes, 0);  // the check above was exercised on crashes too
}

TEST(RunCommandTest, TraceShowsRobotOnCellCentresAndObstaclesInside) {
  const auto out = FreshTempDir("trace2");
  const auto r = RunDynav("run worlds/paper/table3-fast-robot.yaml --runs 4 --trace --quiet --out '" +
                          out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const Trace trace = ParseTrace(ReadFile(out / "table3-fast-robot" / "trace.csv"));
  for (const auto& [key, ticks] : trace) {
    double last_x = -1, last_y = -1;
    for (const auto& [tick, substeps] : ticks) {
      const TraceBody robot = substeps.at(0)[0];
      EXPECT_DOUBLE_EQ(robot.x - std::floor(robot.x), 0.5);
      EXPECT_DOUBLE_EQ(robot.y - std::floor(robot.y), 0.5);
      if (last_x >= 0) {
        EXPECT_LE(std::abs(robot.x - last_x), 2.0);  // v_max 2 in Table III
        EXPECT_LE(std::abs(robot.y - last_y), 2.0);
      }
      last_x = robot.x;
      last_y = robot.y;
      for (const auto& [s, bodies] : substeps) {
        for (size_t o = 1; o < bodies.size(); ++o) {
          EXPECT_GE(bodies[o].x, bodies[o].radius - 0.01);
          EXPECT_LE(bodies[o].x, 100 - bodies[o].radius + 0.01);
          EXPECT_GE(bodies[o].y, bodies[o].radius - 0.01);
          EXPECT_LE(bodies[o].y, 100 - bodies[o].radius + 0.01);
        }
      }
    }
  }
}

TEST(RunCommandTest, OutputIsTheSameForEveryJobCount) {
  const auto one = FreshTempDir("jobs1"), two = FreshTempDir("jobs2");
  ASSERT_EQ(RunDynav("run worlds/paper/table4-dense.yaml --runs 10 --jobs 1 --quiet --out '" + one.string() + "'").status, 0);
  ASSERT_EQ(RunDynav("run worlds/paper/table4-dense.yaml --runs 10 --jobs 2 --quiet --out '" + two.string() + "'").status, 0);
  for (const char* file : {"runs.csv", "summary.md", "summary.json"}) {
    EXPECT_EQ(ReadFile(one / "table4-dense" / file), ReadFile(two / "table4-dense" / file)) << file;
  }
}

TEST(RunCommandTest, ThreeShardsMergedEqualTheUnshardedRun) {
  const auto dir = FreshTempDir("shards");
  const std::string world = "worlds/paper/table1-sparse.yaml --runs 10 --quiet";
  ASSERT_EQ(RunDynav("run " + world + " --out '" + (dir / "whole").string() + "'").status, 0);
  std::string shard_dirs;
  for (int k = 1; k <= 3; ++k) {
    const auto shard = dir / ("shard" + std::to_string(k));
    ASSERT_EQ(RunDynav("run " + world + " --shard " + std::to_string(k) + "/3 --out '" + shard.string() + "'").status, 0);
    shard_dirs += " '" + shard.string() + "'";
  }
  const auto merged = RunDynav("merge --out '" + (dir / "merged").string() + "'" + shard_dirs);
  ASSERT_EQ(merged.status, 0) << merged.err;
  for (const char* file : {"runs.csv", "summary.md", "summary.json", "world.yaml"}) {
    EXPECT_EQ(ReadFile(dir / "whole" / "table1-sparse" / file),
              ReadFile(dir / "merged" / "table1-sparse" / file)) << file;
  }
}

// Issue 26: a second run without --trace kept the first run's trace.csv,
// which its manifest did not list.
TEST(RunCommandTest, ARunOverAnotherExperimentLeavesOnlyItsOwnFilesAllListed) {
  const auto dir = FreshTempDir("stale");
  const std::string run = "run worlds/paper/table1-sparse.yaml --runs 3 --quiet --out '" + dir.string() + "'";
  ASSERT_EQ(RunDynav(run + " --seed 1 --trace").status, 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "table1-sparse" / "trace.csv"));
  ASSERT_EQ(RunDynav(run + " --seed 2").status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "table1-sparse" / "trace.csv"));
  const std::string manifest = ReadFile(dir / "table1-sparse" / "manifest.json");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "table1-sparse")) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != "manifest.json")
      EXPECT_NE(manifest.find("\"file\": \"" + name + "\""), std::string::npos) << name << " is not listed";
  }
}

// Issue 26: these failed only at write time, exit 1, every run lost.
TEST(RunCommandTest, AnUnwritableOutFailsBeforeAnyRunWithExitTwo) {
  const auto dir = FreshTempDir("unwritable");
  std::ofstream(dir / "afile") << "x";
  const std::string run = "run worlds/paper/table1-sparse.yaml --runs 3 --quiet --out ";
  const auto file = RunDynav(run + "'" + (dir / "afile").string() + "'");
  EXPECT_EQ(file.status, 2);
  EXPECT_EQ(file.err, (dir / "afile" / "table1-sparse").string() + ": error: cannot be created: '" +
                          (dir / "afile").string() + "' is a file, not a folder; choose another --out\n");
  // /sys refuses new files even to root, like a read-only mount.
  const auto read_only = RunDynav(run + "/sys/dynav-test-out");
  EXPECT_EQ(read_only.status, 2);
  EXPECT_EQ(read_only.err.rfind("/sys/dynav-test-out/table1-sparse: error: cannot be written: creating a file in '/sys'", 0),
            0u) << read_only.err;
  const auto full = RunDynav(run + "'" + (dir / "full").string() + "'", "DYNAV_TEST_FREE_BYTES=1000");
  EXPECT_EQ(full.status, 2);
  EXPECT_NE(full.err.find("bytes but"), std::string::npos) << full.err;
  EXPECT_EQ(std::count(full.err.begin(), full.err.end(), '\n'), 1) << full.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "full"));
  EXPECT_EQ(file.out + read_only.out + full.out, "");  // no summary: nothing ran
}

// Issue 26: the free-space estimate left traces out. 2 MB holds two runs'
// rows but not their trace (about 1.3 MB written; estimated 4.4 MB).
TEST(RunCommandTest, TheFreeSpaceCheckCountsTheTrace) {
  const auto dir = FreshTempDir("trace-space");
  const std::string run = "run worlds/paper/table1-sparse.yaml --runs 2 --quiet --out '" + dir.string() + "'";
  const auto rows = RunDynav(run, "DYNAV_TEST_FREE_BYTES=2000000");
  EXPECT_EQ(rows.status, 0) << rows.err;
  const auto traced = RunDynav(run + " --trace", "DYNAV_TEST_FREE_BYTES=2000000");
  EXPECT_EQ(traced.status, 2);
  EXPECT_NE(traced.err.find("bytes but"), std::string::npos) << traced.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "table1-sparse" / "trace.csv"));
  // With room, the trace written is within the estimate.
  ASSERT_EQ(RunDynav(run + " --trace").status, 0);
  EXPECT_LT(std::filesystem::file_size(dir / "table1-sparse" / "trace.csv"), 4400000u);
}

// Issue 26: a byte that is not UTF-8 in --out made manifest.json invalid
// JSON, which --resume and merge then refused.
TEST(RunCommandTest, AnOutThatIsNotUtf8StillGivesAManifestResumeReads) {
  const auto dir = FreshTempDir("latin1");
  const std::string run = "run worlds/paper/table1-sparse.yaml --runs 2 --quiet --out '" + dir.string() + "/caf\xe9'";
  ASSERT_EQ(RunDynav(run).status, 0);
  const auto resumed = RunDynav(run + " --resume");
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

TEST(RunCommandTest, ImpossiblePlacementFailsWithExitTwoAndWritesNothing) {
  const auto dir = FreshTempDir("crowded");
  std::string world = ReadFile(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml");
  world.replace(world.find("radius: 5.5"), 11, "radius: 30.0");  // five such disks do not fit
  { std::ofstream(dir / "crowded.yaml") << world; }
  const auto out = dir / "out";
  const auto r = RunDynav("run '" + (dir / "crowded.yaml").string() + "' --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("crowded.yaml: error: cannot place obstacle"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RunCommandTest, EveryMalformedWorldFailsWithExitTwoAndWritesNothing) {
  const auto out = FreshTempDir("malformed-run");
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DYNAV_SOURCE_DIR "/tests/malformed")) {
    if (entry.path().extension() != ".yaml") continue;
    ++worlds;
    const auto r = RunDynav("run '" + entry.path().string() + "' --quiet --out '" + out.string() + "'");
    EXPECT_EQ(r.status, 2) << entry.path();
    EXPECT_NE(r.err.find(": error: "), std::string::npos) << entry.path();
    EXPECT_TRUE(std::filesystem::is_empty(out)) << entry.path();
  }
  EXPECT_GE(worlds, 30);
}

TEST(RunCommandTest, BadUsageExitsTwo) {
  EXPECT_EQ(RunDynav("run").status, 2);
  EXPECT_EQ(RunDynav("run worlds/paper/table1-sparse.yaml --runs 0").status, 2);
  EXPECT_EQ(RunDynav("run worlds/paper/table1-sparse.yaml --shard 3/2").status, 2);
  EXPECT_EQ(RunDynav("run worlds/paper/table1-sparse.yaml --planners Z").status, 2);
  EXPECT_EQ(RunDynav("run worlds/paper/table1-sparse.yaml --bogus").status, 2);
  EXPECT_EQ(RunDynav("run --help").status, 0);
  EXPECT_EQ(RunDynav("--help").status, 0);
}

}  // namespace
}  // namespace dynav
