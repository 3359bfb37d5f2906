// The pairing invariant (docs/MODEL.md, "Pairing"): run k of a world moves
// its obstacles the same way whatever the planner does. Every planner's
// trace of a run is compared sample by sample, bit for bit, over worlds that
// span what the loader accepts: dense and fast, radii 1 to 11, speeds up to
// Box2D's clamp bound, substeps 4 to 64, and a map.
//
// The sampled worlds and runs are few so that the suite stays short;
// DYNAV_PAIRING_RUNS=N adds runs 0..N-1 of every world (scripts/
// pairing_sweep.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dynav/batch.h"
#include "dynav/planner_registry.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "cli_runner.h"
#include "physics/physics_world.h"
#include "report/report_files.h"
#include "trace_reader.h"

namespace dynav {
namespace {

// Every obstacle sample of one run, keyed by (tick, substep, id).
struct SampleKey {
  int tick, substep, id;
  bool operator<(const SampleKey& o) const {
    if (tick != o.tick) return tick < o.tick;
    if (substep != o.substep) return substep < o.substep;
    return id < o.id;
  }
};
using ObstacleTrace = std::map<SampleKey, BodySample>;

class ObstacleTraceRecorder : public RunObserver {
 public:
  explicit ObstacleTraceRecorder(ObstacleTrace* trace) : trace_(trace) {}
  void OnTick(const TickView& view) override {
    for (const BodySample& s : *view.samples)
      if (!s.is_robot) (*trace_)[SampleKey{view.tick, s.substep, s.id}] = s;
  }

 private:
  ObstacleTrace* trace_;
};

bool SameBits(const BodySample& a, const BodySample& b) {
  return a.position.x() == b.position.x() && a.position.y() == b.position.y() &&
         a.velocity.x() == b.velocity.x() && a.velocity.y() == b.velocity.y() && a.radius == b.radius;
}

struct PairingCase {
  std::string label;
  std::string world_file;  // relative to the source tree
  std::vector<WorldOverride> overrides;
  std::vector<int> runs;
  // A world whose planners C and O join the world's own (the map worlds
  // list only A and B).
  std::string planners_from;
};

WorldOverride Set(const std::string& key, const std::string& value) { return {key, value, "pairing_test"}; }

// Returns the number of samples that differ between planners, naming the
// first few in failures.
int CountDifferingSamples(const PairingCase& c) {
  WorldDef world = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/" + c.world_file, c.overrides);
  if (!c.planners_from.empty()) {
    for (const PlannerDef& p : LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/" + c.planners_from).planners)
      if (p.name == "C" || p.name == "O") world.planners.push_back(p);
  }
  int differing = 0;
  std::set<int> runs(c.runs.begin(), c.runs.end());
  if (const char* extra = std::getenv("DYNAV_PAIRING_RUNS"))
    for (int k = 0; k < std::atoi(extra); ++k) runs.insert(k);
  for (int run : runs) {
    std::map<std::string, ObstacleTrace> traces;
    for (const PlannerDef& planner : world.planners) {
      ObstacleTraceRecorder recorder(&traces[planner.name]);
      SimulateRun(world, planner, run, &recorder);
    }
    // Each sample against the first planner's that reached it: planners
    // that outlive the others are compared with each other too.
    std::map<SampleKey, std::pair<std::string, BodySample>> first;
    for (const auto& [name, trace] : traces) {
      for (const auto& [key, sample] : trace) {
        const auto [it, fresh] = first.try_emplace(key, name, sample);
        if (fresh || SameBits(it->second.second, sample)) continue;
        if (++differing <= 3)
          ADD_FAILURE() << std::setprecision(17) << c.label << " run " << run << ": obstacle " << key.id
                        << " at tick " << key.tick << " substep " << key.substep << " is at ("
                        << sample.position.x() << ", " << sample.position.y() << ") moving ("
                        << sample.velocity.x() << ", " << sample.velocity.y() << ") for " << name << " and ("
                        << it->second.second.position.x() << ", " << it->second.second.position.y()
                        << ") moving (" << it->second.second.velocity.x() << ", "
                        << it->second.second.velocity.y() << ") for " << it->second.first;
      }
    }
  }
  return differing;
}

// The four planners of the paper worlds (A, B, C, O) meet the same obstacles.
const std::vector<PairingCase>& Cases() {
  static const std::vector<PairingCase> cases = {
      // The dense worlds that first broke the pairing: 40 obstacles at speed
      // 2 (run 12 diverged at tick 62) and 60 of radius 3.
      {"40 obstacles, speed 2, 17 substeps", "worlds/paper/table1-sparse.yaml",
       {Set("obstacles.count", "40"), Set("obstacles.max_speed", "2.0"), Set("physics.substeps", "17")},
       {12, 13}},
      {"60 obstacles of radius 3, speed 2", "worlds/paper/table1-sparse.yaml",
       {Set("obstacles.count", "60"), Set("obstacles.radius", "3.0"), Set("obstacles.max_speed", "2.0"),
        Set("physics.substeps", "17")},
       {10, 147}},
      // Radius 1: as many as the arena takes at this spawn clearance, at
      // speed 4 and the least substeps the clamp allows.
      {"150 obstacles of radius 1, speed 4", "worlds/paper/table1-sparse.yaml",
       {Set("obstacles.count", "150"), Set("obstacles.radius", "1.0"), Set("obstacles.max_speed", "4.0"),
        Set("physics.substeps", "26"), Set("obstacles.speed", "uniform")},
       {0, 1}},
      // Radius 11, as many as placement allows.
      {"10 obstacles of radius 11, speed 3", "worlds/paper/table1-sparse.yaml",
       {Set("obstacles.count", "10"), Set("obstacles.radius", "11.0"), Set("obstacles.max_speed", "3.0"),
        Set("physics.substeps", "7")},
       {0, 1}},
      // The loader's substep range: 4 (the paper's) with speeds at the
      // clamp bound, and 64.
      {"10 obstacles at the clamp bound, 4 substeps", "worlds/paper/table1-sparse.yaml",
       {Set("obstacles.count", "10"), Set("obstacles.max_speed", "2.4")},
       {0, 1, 2}},
      {"30 obstacles, speed 4, 64 substeps", "worlds/paper/table1-sparse.yaml",
       {Set("obstacles.count", "30"), Set("obstacles.radius", "3.0"), Set("obstacles.max_speed", "4.0"),
        Set("physics.substeps", "64")},
       {0}},
      // A map: obstacles bouncing off the static outline.
      {"room map, 40 obstacles", "worlds/maps-room-64-64-8.yaml",
       {Set("obstacles.count", "40"), Set("obstacles.max_speed", "2.0"), Set("physics.substeps", "12"),
},
       {0, 1},
       "worlds/paper/table1-sparse.yaml"},
  };
  return cases;
}

class PairingTest : public ::testing::TestWithParam<int> {};

TEST_P(PairingTest, EveryPlannerMeetsTheSameObstacles) {
  EXPECT_EQ(CountDifferingSamples(Cases()[GetParam()]), 0);
}

// The course a run reads is Box2D stepping the obstacles alone: a run whose
// robot drives through the obstacles' paths (A, which crashes in table IV)
// sees the same states as a bare PhysicsWorld stepped as often.
TEST(PairingTest, TheRunsObstaclesAreThePhysicsOfTheObstaclesAlone) {
  const WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table4-dense.yaml");
  const int run = 3;
  PhysicsWorld bare(world, PlaceObstacles(world, run));
  std::vector<ObstacleState> states;
  ObstacleTrace trace;
  ObstacleTraceRecorder recorder(&trace);
  const RunRecord record = SimulateRun(world, world.planners.front(), run, &recorder);
  ASSERT_GT(record.ticks, 10);
  const int substeps = world.physics.substeps;
  int compared = 0;
  for (int boundary = 0; boundary <= record.ticks * substeps; ++boundary) {
    if (boundary > 0) bare.Step(1.0 / substeps);
    bare.GetObstacles(&states);
    const int tick = boundary == 0 ? 0 : (boundary - 1) / substeps;
    const int substep = boundary - tick * substeps;
    for (size_t i = 0; i < states.size(); ++i) {
      const BodySample& s = trace.at(SampleKey{tick, substep, static_cast<int>(i)});
      ASSERT_TRUE(SameBits(s, BodySample{substep, false, static_cast<int>(i), states[i].position,
                                         states[i].velocity, states[i].radius}))
          << "obstacle " << i << " tick " << tick << " substep " << substep;
      ++compared;
    }
  }
  EXPECT_EQ(compared, (record.ticks * substeps + 1) * static_cast<int>(states.size()));
}

// The same from what `dynav run --trace` writes: trace.csv's obstacle rows
// of every planner of a run agree where both planners' runs went.
TEST(PairingTest, TraceCsvShowsEveryPlannerTheSameObstacles) {
  const PairingCase& c = Cases()[0];
  const WorldDef world = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/" + c.world_file, c.overrides);
  const auto dir = testing::FreshTempDir("pairing-trace");
  std::ofstream(dir / "dense.yaml") << FormatWorldYaml(world);
  const testing::CliResult result = testing::RunDynav(
      "run " + testing::Quote(dir / "dense.yaml") + " --runs 14 --shard 13/14 --trace --quiet --out " +
      testing::Quote(dir / "out"));
  ASSERT_EQ(result.status, 0) << result.err;
  const testing::Trace trace = testing::ParseTrace(testing::ReadFile(dir / "out" / world.name / "trace.csv"));
  ASSERT_EQ(trace.size(), world.planners.size());
  // Each tick's bodies against the first planner's that reached the tick.
  std::map<std::pair<int, int>, const std::vector<testing::TraceBody>*> first;
  int compared = 0, differing = 0;
  for (const auto& [planner_run, ticks] : trace) {
    for (const auto& [tick, substeps] : ticks) {
      for (const auto& [substep, bodies] : substeps) {
        const auto [it, fresh] = first.try_emplace({tick, substep}, &bodies);
        if (fresh) continue;
        for (size_t i = 1; i < bodies.size(); ++i, ++compared)  // index 0 is the robot
          differing += bodies[i].x != (*it->second)[i].x || bodies[i].y != (*it->second)[i].y;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_EQ(differing, 0);
  std::filesystem::remove_all(dir);
}

// RunBatch plays a run's planners on one shared course (SharedCourse); each
// planner batched alone simulates its own. Their runs.csv must agree byte
// for byte: ballistic obstacles, a crowd that does not see the robot (shared),
// and one that does (not shared; every planner moves its own crowd).
TEST(PairingTest, ASharedCourseChangesNoRecord) {
  struct Case {
    const char* file;
    bool sees_robot;
  };
  for (const Case& c : {Case{"worlds/paper/table4-dense.yaml", false},
                        Case{"worlds/crowd/circle-crossing-5.yaml", false},
                        Case{"worlds/crowd/circle-crossing-5.yaml", true}}) {
    WorldDef world = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/" + c.file);
    world.obstacles.crowd.sees_robot = c.sees_robot;
    // The loader refuses the oracle beside a crowd that sees the robot
    // (OracleUnavailable): its future depends on the robot.
    if (c.sees_robot)
      world.planners.erase(std::remove_if(world.planners.begin(), world.planners.end(),
                                          [](const PlannerDef& p) { return p.type == "oracle"; }),
                           world.planners.end());
    ASSERT_GT(world.planners.size(), 1u) << c.file;
    BatchOptions together;
    together.runs = 6;
    const BatchResult shared = RunBatch(world, together);
    std::vector<RunRecord> alone;
    for (const PlannerDef& p : world.planners) {
      BatchOptions one = together;
      one.planners = {p.name};
      const BatchResult result = RunBatch(world, one);
      alone.insert(alone.end(), result.records.begin(), result.records.end());
    }
    EXPECT_EQ(FormatRunsCsv(shared.records, CounterNames(world)), FormatRunsCsv(alone, CounterNames(world)))
        << c.file << (c.sees_robot ? " (agents see the robot)" : "");
  }
}

INSTANTIATE_TEST_SUITE_P(AcceptedRange, PairingTest, ::testing::Range(0, static_cast<int>(Cases().size())));

}  // namespace
}  // namespace dynav
