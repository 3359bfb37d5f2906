// LoadWorld / LoadWorldFromString: defaults, every key, the paper worlds, and
// errors that point at the right line and column.
#include "dynav/world_loader.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "dynav/input_error.h"
#include "dynav/world_writer.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

// Every key with a value other than its default (the random obstacles' keys,
// errors beside a list, are in kRandomObstacles).
constexpr char kFullWorld[] = R"(
name: full_world-1.0
seed: 9223372036854775807
runs: 7
max_ticks: 300
arena: {width: 40, height: 30}
robot:
  start: [2, 3]
  goal: [37, 25]
  max_speed: 3
  radius: 0.25
  goal_tolerance: 1.5
obstacles:
  radius: 2
  list:
    - {position: [10, 10], velocity: [0.5, -0.5], radius: 1}
    - {position: [20.5, 15]}
physics: {substeps: 8}
planners:
  Z: {type: astar-apf, heuristic: octile, safety_margin: 0, sensing_radius: 12.5,
      influence_radius: 6, repulsion_gain: 2.5, repulsion_radius: 5, opposite_discount: 1,
      search: local, opposite_cost: lower, opposite_of: path, repulsion: force, shade: disk,
      local_moves: all}
  A: {type: astar}
reference:
  table: II
  Z: {iterations: 10, distance: 20.5, failure_rate: 1, runs: 40}
)";

TEST(WorldLoader, DefaultsForAnAlmostEmptyWorld) {
  const WorldDef world = LoadWorldFromString("name: tiny\n", "dir/tiny.yaml");
  const WorldDef defaults;
  EXPECT_EQ(world.name, "tiny");
  EXPECT_EQ(world.source_path, "dir/tiny.yaml");
  EXPECT_EQ(world.seed, defaults.seed);
  EXPECT_EQ(world.runs, 20);
  EXPECT_EQ(world.max_ticks, 2000);
  EXPECT_EQ(world.arena.width, 100);
  EXPECT_EQ(world.arena.height, 100);
  EXPECT_TRUE(world.arena.map_path.empty());
  EXPECT_EQ(world.robot.start, (Cell{1, 1}));
  EXPECT_EQ(world.robot.goal, (Cell{98, 98}));
  EXPECT_EQ(world.robot.max_speed, 1);
  EXPECT_DOUBLE_EQ(world.robot.EffectiveGoalTolerance(), 1.0);
  EXPECT_EQ(world.obstacles.count, 5);
  EXPECT_FALSE(world.obstacles.has_list);
  EXPECT_EQ(world.obstacles.speed, SpeedMode::kFixed);
  EXPECT_EQ(world.physics.substeps, 4);
  ASSERT_EQ(world.planners.size(), 2u);
  EXPECT_EQ(world.planners[0].name, "A");
  EXPECT_EQ(world.planners[0].type, "astar");
  EXPECT_EQ(world.planners[1].name, "B");
  EXPECT_EQ(world.planners[1].type, "astar-apf");
  EXPECT_DOUBLE_EQ(world.planners[1].Params<ApfParams>().influence_radius, PlannerDef().Params<ApfParams>().influence_radius);
  EXPECT_TRUE(world.reference.table.empty());
  EXPECT_TRUE(world.reference.rows.empty());
}

TEST(WorldLoader, EveryKeyIsRead) {
  const WorldDef world = LoadWorldFromString(kFullWorld, "full.yaml");
  EXPECT_EQ(world.name, "full_world-1.0");
  EXPECT_EQ(world.seed, 9223372036854775807ull);
  EXPECT_EQ(world.runs, 7);
  EXPECT_EQ(world.max_ticks, 300);
  EXPECT_EQ(world.arena.width, 40);
  EXPECT_EQ(world.arena.height, 30);
  EXPECT_EQ(world.robot.start, (Cell{2, 3}));
  EXPECT_EQ(world.robot.goal, (Cell{37, 25}));
  EXPECT_EQ(world.robot.max_speed, 3);
  EXPECT_DOUBLE_EQ(world.robot.radius, 0.25);
  EXPECT_DOUBLE_EQ(world.robot.EffectiveGoalTolerance(), 1.5);
  EXPECT_DOUBLE_EQ(world.obstacles.radius, 2.0);
  EXPECT_TRUE(world.obstacles.has_list);
  ASSERT_EQ(world.obstacles.list.size(), 2u);
  EXPECT_EQ(world.obstacles.list[0].position, Vec2(10, 10));
  EXPECT_EQ(world.obstacles.list[0].velocity, Vec2(0.5, -0.5));
  EXPECT_DOUBLE_EQ(world.obstacles.list[0].radius, 1.0);
  EXPECT_EQ(world.obstacles.list[1].velocity, Vec2::Zero());
  EXPECT_DOUBLE_EQ(world.obstacles.list[1].radius, 2.0);  // obstacles.radius
  EXPECT_EQ(world.physics.substeps, 8);
  ASSERT_EQ(world.planners.size(), 2u);
  const PlannerDef& z = world.planners[0];  // file order, not sorted
  EXPECT_EQ(z.name, "Z");
  EXPECT_EQ(z.type, "astar-apf");
  EXPECT_EQ(z.Params<ApfParams>().heuristic, Heuristic::kOctile);
  EXPECT_DOUBLE_EQ(z.sensing.safety_margin, 0.0);
  EXPECT_DOUBLE_EQ(z.sensing.sensing_radius, 12.5);
  EXPECT_DOUBLE_EQ(z.Params<ApfParams>().influence_radius, 6.0);
  EXPECT_DOUBLE_EQ(z.Params<ApfParams>().repulsion_gain, 2.5);
  EXPECT_DOUBLE_EQ(z.Params<ApfParams>().repulsion_radius, 5.0);
  EXPECT_DOUBLE_EQ(z.Params<ApfParams>().opposite_discount, 1.0);
  EXPECT_EQ(z.Params<ApfParams>().search, ApfSearch::kLocal);
  EXPECT_EQ(z.Params<ApfParams>().opposite_cost, ApfOppositeCost::kLower);
  EXPECT_EQ(z.Params<ApfParams>().opposite_of, ApfOppositeOf::kPath);
  EXPECT_EQ(z.Params<ApfParams>().repulsion, ApfRepulsion::kForce);
  EXPECT_EQ(z.Params<ApfParams>().shade, ApfShade::kDisk);
  EXPECT_EQ(z.Params<ApfParams>().local_moves, ApfMoves::kAll);
  EXPECT_EQ(world.planners[1].name, "A");
  EXPECT_EQ(world.planners[1].Params<AstarParams>().heuristic, Heuristic::kEuclidean);
  EXPECT_EQ(world.reference.table, "II");
  ASSERT_EQ(world.reference.rows.size(), 1u);
  EXPECT_EQ(world.reference.rows[0].planner, "Z");
  EXPECT_DOUBLE_EQ(world.reference.rows[0].iterations, 10.0);
  EXPECT_DOUBLE_EQ(world.reference.rows[0].distance, 20.5);
  EXPECT_DOUBLE_EQ(world.reference.rows[0].failure_rate, 1.0);
  EXPECT_EQ(world.reference.rows[0].runs, 40);
}

TEST(WorldLoader, RandomObstacleKeysAreRead) {
  const WorldDef world = LoadWorldFromString(
      "obstacles: {count: 3, radius: 2, max_speed: 1.25, speed: uniform, spawn_clearance: 4.5}\n", "w.yaml");
  EXPECT_EQ(world.obstacles.count, 3);
  EXPECT_DOUBLE_EQ(world.obstacles.max_speed, 1.25);
  EXPECT_EQ(world.obstacles.speed, SpeedMode::kUniform);
  EXPECT_DOUBLE_EQ(world.obstacles.spawn_clearance, 4.5);
}

TEST(WorldLoader, ZeroRandomObstaclesAndAnEmptyList) {
  EXPECT_EQ(LoadWorldFromString("obstacles: {count: 0}", "w.yaml").obstacles.count, 0);
  const WorldDef listed = LoadWorldFromString("obstacles: {list: []}", "w.yaml");
  EXPECT_TRUE(listed.obstacles.has_list);
  EXPECT_TRUE(listed.obstacles.list.empty());
}

TEST(WorldLoader, MapPathIsResolvedAgainstTheWorldFolder) {
  const fs::path folder = fs::temp_directory_path() / "dynav_world_loader_test";
  fs::create_directories(folder / "maps");
  std::ofstream(folder / "maps" / "tiny.map") << "type octile\nheight 4\nwidth 4\nmap\n"
                                                 "....\n....\n....\n....\n";
  const fs::path world_file = folder / "world.yaml";
  std::ofstream(world_file) << "arena: {map: maps/tiny.map}\nrobot: {start: [0, 0], goal: [3, 3]}\n";
  const WorldDef world = LoadWorld(world_file.string());
  EXPECT_EQ(world.source_path, world_file.string());
  EXPECT_EQ(world.arena.map_path, "maps/tiny.map");
  EXPECT_EQ(world.arena.map_resolved_path, (folder / "maps" / "tiny.map").string());
  fs::remove_all(folder);
}

// Everything a world defines, as text, so that two worlds can be compared.
std::string Describe(const WorldDef& w) {
  std::ostringstream out;
  out << w.runs << ' ' << w.max_ticks << ' ' << w.arena.width << 'x' << w.arena.height << ' '
      << w.arena.map_path << " robot " << w.robot.start.x << ',' << w.robot.start.y << ' '
      << w.robot.goal.x << ',' << w.robot.goal.y << ' ' << w.robot.max_speed << ' '
      << w.robot.radius << ' ' << w.robot.goal_tolerance << " obstacles " << w.obstacles.count
      << ' ' << w.obstacles.radius << ' ' << w.obstacles.max_speed << ' '
      << static_cast<int>(w.obstacles.speed) << ' ' << w.obstacles.spawn_clearance << ' '
      << w.obstacles.has_list << " substeps " << w.physics.substeps;
  // The planners with every parameter of their types, as world.yaml spells them.
  for (const WorldField& field : WorldFields(w))
    if (field.path.front() == "planners") {
      for (const std::string& part : field.path) out << (&part == &field.path.front() ? " " : ".") << part;
      out << '=' << field.value;
    }
  return out.str();
}

WorldDef LoadPaperWorld(const std::string& name) {
  return LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/worlds/paper/" + name + ".yaml");
}

TEST(WorldLoader, PaperWorldsDifferOnlyInWhatTheTablesState) {
  const WorldDef sparse = LoadPaperWorld("table1-sparse");
  const WorldDef fast_obstacles = LoadPaperWorld("table2-fast-obstacles");
  const WorldDef fast_robot = LoadPaperWorld("table3-fast-robot");
  const WorldDef dense = LoadPaperWorld("table4-dense");

  EXPECT_EQ(sparse.obstacles.count, 5);
  EXPECT_DOUBLE_EQ(sparse.obstacles.max_speed, 1.0);
  EXPECT_EQ(sparse.robot.max_speed, 1);
  EXPECT_DOUBLE_EQ(fast_obstacles.obstacles.max_speed, 2.0);
  EXPECT_EQ(fast_robot.robot.max_speed, 2);
  EXPECT_EQ(dense.obstacles.count, 10);

  // Undo the one stated difference: what is left must match table I exactly.
  WorldDef two = fast_obstacles;
  two.obstacles.max_speed = sparse.obstacles.max_speed;
  WorldDef three = fast_robot;
  three.robot.max_speed = sparse.robot.max_speed;
  WorldDef four = dense;
  four.obstacles.count = sparse.obstacles.count;
  EXPECT_EQ(Describe(two), Describe(sparse));
  EXPECT_EQ(Describe(three), Describe(sparse));
  EXPECT_EQ(Describe(four), Describe(sparse));

  // Shared calibration as SPEC section 6 writes it.
  EXPECT_EQ(sparse.arena.width, 100);
  EXPECT_EQ(sparse.robot.goal, (Cell{98, 98}));
  EXPECT_EQ(sparse.runs, 20);
  EXPECT_EQ(sparse.max_ticks, 2000);
  EXPECT_DOUBLE_EQ(sparse.obstacles.radius, 5.5);
  EXPECT_DOUBLE_EQ(sparse.obstacles.spawn_clearance, 3.0);
  ASSERT_EQ(sparse.planners.size(), 4u);  // A and B, then C and O beyond the paper
  EXPECT_EQ(sparse.planners[1].type, "astar-apf");
  EXPECT_EQ(sparse.planners[2].type, "predictive");
  EXPECT_EQ(sparse.planners[3].type, "oracle");
  EXPECT_DOUBLE_EQ(sparse.planners[1].Params<ApfParams>().influence_radius, 16.0);

  // Distinct seeds, names and tables.
  EXPECT_NE(sparse.seed, fast_obstacles.seed);
  EXPECT_NE(fast_obstacles.seed, fast_robot.seed);
  EXPECT_NE(fast_robot.seed, dense.seed);
  EXPECT_NE(sparse.seed, dense.seed);
  EXPECT_EQ(sparse.name, "table1-sparse");
  EXPECT_EQ(dense.name, "table4-dense");
}

TEST(WorldLoader, PaperWorldsCarryTheMeanRows) {
  struct Expected {
    const char* world;
    const char* table;
    double a[3];
    double b[3];
  };
  const Expected expected[] = {
      {"table1-sparse", "I", {81.6, 106.6925, 0.5}, {131.35, 174.6321, 0.05}},
      {"table2-fast-obstacles", "II", {61.65, 80.3894, 0.65}, {99.55, 134.8286, 0.6}},
      {"table3-fast-robot", "III", {41.35, 110.3418, 0.35}, {82.65, 210.1788, 0.0}},
      {"table4-dense", "IV", {47.8, 64.0555, 0.9}, {148.3, 198.1589, 0.55}},
  };
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.world);
    const ReferenceDef reference = LoadPaperWorld(e.world).reference;
    EXPECT_EQ(reference.table, e.table);
    ASSERT_EQ(reference.rows.size(), 2u);
    const double* values[] = {e.a, e.b};
    for (int i = 0; i < 2; ++i) {
      const ReferenceRow& row = reference.rows[i];
      EXPECT_EQ(row.planner, i == 0 ? "A" : "B");
      EXPECT_DOUBLE_EQ(row.iterations, values[i][0]);
      EXPECT_DOUBLE_EQ(row.distance, values[i][1]);
      EXPECT_DOUBLE_EQ(row.failure_rate, values[i][2]);
      EXPECT_EQ(row.runs, 20);
    }
  }
}

// Loads yaml that must fail and checks where and what the error says.
void ExpectError(const std::string& yaml, int line, int column, const std::string& message) {
  SCOPED_TRACE(yaml);
  try {
    LoadWorldFromString(yaml, "bad.yaml");
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
  }
}

TEST(WorldLoaderErrors, UnknownKeySuggestsTheNearestName) {
  ExpectError("obstacles:\n  count: 3\n  raduis: 2\n", 3, 3,
              "unknown key 'raduis' in obstacles; did you mean 'radius'?");
  ExpectError("name: a\nSeed: 3\n", 2, 1, "did you mean 'seed'?");
  ExpectError("max_tick: 10\n", 1, 1, "did you mean 'max_ticks'?");
  ExpectError("planners:\n  A: {type: astar, sensing_raduis: 3}\n", 2, 20,
              "unknown key 'sensing_raduis' in planners.A; did you mean 'sensing_radius'?");
  ExpectError("robot: {strat: [1, 1]}\n", 1, 9, "did you mean 'start'?");
  // Nothing close: list what is allowed instead.
  ExpectError("physics: {gravity: 9.81}\n", 1, 11, "expected one of: substeps");
}

TEST(WorldLoaderErrors, DuplicateKeyAtItsSecondOccurrence) {
  ExpectError("name: a\nruns: 3\nname: b\n", 3, 1, "duplicate key 'name' (first given at line 1, column 1)");
  ExpectError("robot: {radius: 0.5, max_speed: 1, radius: 0.7}\n", 1, 36, "duplicate key 'radius'");
  ExpectError("planners:\n  A: {type: astar}\n  A: {type: astar-apf}\n", 3, 3, "duplicate key 'A'");
}

TEST(WorldLoaderErrors, WrongType) {
  ExpectError("runs: twenty\n", 1, 7, "runs: expected an integer, got 'twenty'");
  ExpectError("runs: 2.5\n", 1, 7, "runs: expected an integer, got '2.5'");
  ExpectError("runs: \"20\"\n", 1, 7, "expected an integer, got the quoted string '20'");
  ExpectError("name: [a, b]\n", 1, 7, "name: expected a string, got a sequence");
  ExpectError("robot: {radius: big}\n", 1, 17, "robot.radius: expected a number, got 'big'");
  ExpectError("robot: {start: [1, x]}\n", 1, 20, "robot.start[1]: expected an integer, got 'x'");
  ExpectError("robot: {goal: 5}\n", 1, 15, "robot.goal: expected a sequence, got '5'");
  ExpectError("robot: {goal: [5]}\n", 1, 15, "expected [x, y] (two integers), got 1 values");
  ExpectError("arena: 100\n", 1, 8, "arena: expected a map of keys, got '100'");
  ExpectError("max_ticks:\n", 1, 1, "max_ticks: expected an integer, got nothing");
}

TEST(WorldLoaderErrors, NanAndInfinity) {
  ExpectError("obstacles:\n  radius: .nan\n", 2, 11, "obstacles.radius: NaN is not allowed");
  ExpectError("obstacles: {radius: NaN}\n", 1, 21, "NaN is not allowed");
  ExpectError("obstacles: {max_speed: -.inf}\n", 1, 24, "infinity is not allowed");
  ExpectError("robot: {radius: 1e999}\n", 1, 17, "out of the range of a double");
  ExpectError("obstacles: {list: [{position: [.nan, 3]}]}\n", 1, 32,
              "obstacles.list[0].position[0]: NaN is not allowed");
}

TEST(WorldLoaderErrors, OutOfRange) {
  ExpectError("runs: 0\n", 1, 7, "runs: must be an integer in [1, 1000000], got '0'");
  ExpectError("max_ticks: 1000001\n", 1, 12, "must be an integer in [1, 1000000]");
  ExpectError("arena: {width: 4097}\n", 1, 16, "arena.width: must be an integer in [1, 4096]");
  ExpectError("physics: {substeps: 0}\n", 1, 21, "must be an integer in [1, 64]");
  ExpectError("robot: {max_speed: 11}\n", 1, 20, "robot.max_speed: must be an integer in [1, 10]");
  ExpectError("robot: {radius: 0}\n", 1, 17, "robot.radius: must be > 0, got 0");
  ExpectError("obstacles: {max_speed: -1}\n", 1, 24, "must be >= 0, got -1");
  ExpectError("obstacles: {spawn_clearance: -0.1}\n", 1, 30, "must be >= 0");
  ExpectError("seed: -3\n", 1, 7, "seed: must be an integer in [0, 9223372036854775807], got '-3'");
  ExpectError("runs: 99999999999999999999\n", 1, 7, "must be an integer in [1, 1000000]");
  ExpectError("planners:\n  B: {type: astar-apf, opposite_discount: 0}\n", 2, 43,
              "planners.B.opposite_discount: must be in (0, 1], got 0");
  ExpectError("reference: {table: I, A: {iterations: 1, distance: 2, failure_rate: 1.01}}\n", 1, 69,
              "reference.A.failure_rate: must be in [0, 1], got 1.01");
  ExpectError("obstacles: {max_speed: 100}\n", 1, 24,
              "obstacles.max_speed: 5 obstacles at speed 100 can reach 223.6");
}

TEST(WorldLoaderErrors, BsReadingsAreNamedChoices) {
  ExpectError("planners:\n  B: {type: astar-apf, search: greedy}\n", 2, 32,
              "planners.B.search: unknown value 'greedy' (expected one of: grid, local)");
  ExpectError("planners:\n  B: {type: astar-apf, opposite_cost: less}\n", 2, 39, "expected one of: raise, lower");
  ExpectError("planners:\n  B: {type: astar-apf, opposite_of: goal}\n", 2, 37, "expected one of: threat, path");
  ExpectError("planners:\n  B: {type: astar-apf, repulsion: field}\n", 2, 35, "expected one of: cost, force");
  ExpectError("planners:\n  B: {type: astar-apf, shade: all}\n", 2, 31, "expected one of: scope, disk");
  ExpectError("planners:\n  B: {type: astar-apf, local_moves: 4}\n", 2, 37, "expected one of: all, eight");
  ExpectError("planners:\n  A: {type: astar, repulsion: force}\n", 2, 20,
              "planners.A.repulsion applies to type astar-apf only");
}

TEST(WorldLoaderErrors, Placement) {
  ExpectError("robot: {start: [100, 1]}\n", 1, 16, "robot.start: [100, 1] lies outside the 100 x 100 arena");
  ExpectError("robot: {goal: [-1, 5]}\n", 1, 15, "robot.goal: [-1, 5] lies outside");
  ExpectError("arena: {width: 50}\nrobot: {goal: [60, 10]}\n", 2, 15, "outside the 50 x 100 arena");
  ExpectError("robot:\n  start: [4, 4]\n  goal: [4, 4]\n", 3, 9, "the goal [4, 4] equals the start");
  ExpectError("arena: {width: 20, height: 20}\n", 1, 1, "do not fit the 20 x 20 arena");
  ExpectError("arena: {width: 1, height: 20}\nrobot: {goal: [0, 5]}\n", 1, 1, "do not fit the 1 x 20 arena");
  ExpectError("obstacles:\n  list:\n    - {position: [1, 50], radius: 1.5}\n", 3, 7,
              "obstacles.list[0]: the disk of radius 1.5 at (1, 50) does not lie inside");
  ExpectError("obstacles:\n  list:\n    - {position: [1.5, 1.5], radius: 1}\n", 3, 7,
              "overlaps the robot at its start [1, 1]");
  ExpectError("obstacles:\n  list:\n    - {position: [50, 50]}\n    - {position: [50, 52]}\n", 4, 7,
              "obstacles.list[1]: overlaps obstacles.list[0]");
  ExpectError("arena: {width: 2, height: 200}\nrobot: {start: [0, 0], goal: [1, 1]}\n"
              "obstacles: {radius: 1.5}\n", 3, 21, "does not fit in the 2 x 200 arena");
}

TEST(WorldLoaderErrors, RobotDiskMustFitAtStartAndGoal) {
  // Touching the border is allowed (radius 0.5 on a border cell), overlapping not.
  EXPECT_NO_THROW(LoadWorldFromString("robot: {start: [0, 0], goal: [99, 99], radius: 0.5}\n", "w.yaml"));
  ExpectError("robot: {start: [0, 3], radius: 0.8}\n", 1, 16,
              "robot.start: the robot's disk of radius 0.8 on [0, 3] reaches out of the 100 x 100 arena");
  ExpectError("robot: {goal: [99, 3], radius: 0.6}\n", 1, 15, "robot.goal: the robot's disk of radius 0.6");
  // A default cell is reported at the radius that makes it fail.
  ExpectError("arena: {width: 3, height: 3}\nrobot: {goal: [2, 2], radius: 2}\n", 2, 31,
              "robot.radius: the robot's disk of radius 2 on [1, 1] reaches out");
}

// The speed bound of a list is sqrt(sum r^2 v^2) / r_min: a slow big disk
// carries enough energy to make a small one fast.
TEST(WorldLoaderErrors, ListedObstaclesSpeedBound) {
  const std::string two = "obstacles:\n  list:\n    - {position: [50, 50], radius: 0.05, velocity: [1, 0]}\n"
                          "    - {position: [20, 20], radius: 5, velocity: [";
  EXPECT_NO_THROW(LoadWorldFromString(two + "0.07, 0]}\n", "w.yaml"));  // bound 7.07 < 8 / 1.05
  ExpectError(two + "0.08, 0]}\n", 3, 5, "obstacles.list: the listed obstacles can reach 8.06");
}

TEST(WorldLoaderErrors, Choices) {
  ExpectError("planners:\n  A: {type: astra}\n", 2, 13,
              "planners.A.type: unknown value 'astra'; did you mean 'astar'?");
  ExpectError("planners:\n  A: {type: astar, heuristic: octil}\n", 2, 31, "did you mean 'octile'?");
  ExpectError("obstacles: {speed: Uniform}\n", 1, 20, "did you mean 'uniform'?");
}

TEST(WorldLoaderErrors, MissingRequiredValueAtTheParent) {
  ExpectError("planners:\n  A:\n    safety_margin: 0.5\n", 3, 5, "planners.A: missing required key 'type'");
  ExpectError("reference:\n  A: {iterations: 1, distance: 2, failure_rate: 0}\n", 2, 3,
              "reference: missing required key 'table'");
  ExpectError("obstacles:\n  list:\n    - velocity: [1, 0]\n", 3, 7,
              "obstacles.list[0]: missing required key 'position'");
}

TEST(WorldLoaderErrors, KeysThatExcludeEachOther) {
  ExpectError("planners:\n  A: {type: astar, influence_radius: 8}\n", 2, 20,
              "planners.A.influence_radius applies to type astar-apf only");
  ExpectError("obstacles:\n  list: []\n  count: 3\n", 3, 3, "obstacles.count and obstacles.list exclude each other");
  ExpectError("arena: {map: x.map, height: 3}\n", 1, 21, "arena.height cannot be given with arena.map");
  ExpectError("reference: {table: I, C: {iterations: 1, distance: 2, failure_rate: 0}}\n", 1, 23,
              "reference.C names no planner of this world");
}

TEST(WorldLoaderErrors, Names) {
  ExpectError("name: ../x\n", 1, 7, "name: '../x' is not a safe name");
  ExpectError("name: .hidden\n", 1, 7, "is not a safe name");
  ExpectError("name: \"\"\n", 1, 7, "is not a safe name");
  ExpectError("name: a b\n", 1, 7, "is not a safe name");
  ExpectError("planners:\n  \"A,B\": {type: astar}\n", 2, 3, "planner name 'A,B' is not a safe name");
  ExpectError("planners: {}\n", 1, 11, "planners: lists no planner");
}

// Every integer key of the page, in a document that sets it to VALUE: each
// reads through the same reader, so each takes plain digits (and a sign)
// and rejects `2.0`, `1e1`, `0x10` and a quoted number alike.
struct IntegerKey {
  const char* path;
  std::string yaml_before, yaml_after;  // around VALUE
  const char* good;
};

const IntegerKey kIntegerKeys[] = {
    {"seed", "seed: ", "\n", "+7"},
    {"runs", "runs: ", "\n", "3"},
    {"max_ticks", "max_ticks: ", "\n", "30"},
    {"arena.width", "arena: {height: 100, width: ", "}\n", "100"},
    {"arena.height", "arena: {width: 100, height: ", "}\n", "100"},
    {"robot.start[0]", "robot: {start: [", ", 1]}\n", "2"},
    {"robot.goal[1]", "robot: {goal: [5, ", "]}\n", "6"},
    {"robot.max_speed", "robot: {max_speed: ", "}\n", "2"},
    {"obstacles.count", "obstacles: {count: ", "}\n", "3"},
    {"physics.substeps", "physics: {substeps: ", "}\n", "8"},
    {"planners.C.horizon", "planners:\n  C: {type: predictive, horizon: ", "}\n", "10"},
    {"reference.A.runs",
     "planners: {A: {type: astar}}\nreference:\n  table: I\n  A: {iterations: 1, distance: 2, failure_rate: 0, runs: ",
     "}\n", "20"},
};

TEST(WorldLoaderKeyForms, EveryIntegerKeyRejectsTheSameForms) {
  for (const IntegerKey& key : kIntegerKeys) {
    SCOPED_TRACE(key.path);
    EXPECT_NO_THROW(LoadWorldFromString(key.yaml_before + key.good + key.yaml_after, "w.yaml"));
    for (const std::string bad : {"2.0", "1e1", "0x10", "\"20\"", "2.5", "twenty"}) {
      try {
        LoadWorldFromString(key.yaml_before + bad + key.yaml_after, "bad.yaml");
        ADD_FAILURE() << key.path << ": " << bad << " was accepted";
      } catch (const InputError& e) {
        EXPECT_EQ(e.message().rfind(std::string(key.path) + ": expected an integer, got ", 0), 0u) << e.what();
        EXPECT_GT(e.line(), 0) << e.what();
      }
    }
  }
}

TEST(WorldLoaderKeyForms, SeedRangeIsTheSeedOptions) {
  EXPECT_EQ(LoadWorldFromString("seed: 9223372036854775807\n", "w.yaml").seed, 9223372036854775807ull);
  ExpectError("seed: 9223372036854775808\n", 1, 7, "seed: must be an integer in [0, 9223372036854775807]");
  ExpectError("seed: 18446744073709551615\n", 1, 7, "seed: must be an integer in [0, 9223372036854775807]");
  // --seed: the same bounds, in the same words.
  const auto ok = testing::RunDynav("check worlds/paper/table1-sparse.yaml");
  ASSERT_EQ(ok.status, 0) << ok.err;
  const auto cli = testing::RunDynav("run worlds/paper/table1-sparse.yaml --seed 9223372036854775808");
  EXPECT_EQ(cli.status, 2);
  EXPECT_NE(cli.err.find("--seed expects an integer in [0, 9223372036854775807]"), std::string::npos) << cli.err;
}

TEST(WorldLoaderKeyForms, ReferenceTableIsOneOfThePapers) {
  const std::string rows = "\n  A: {iterations: 1, distance: 2, failure_rate: 0}\n";
  for (const char* table : {"I", "II", "III", "IV", "\"IV\""})
    EXPECT_NO_THROW(LoadWorldFromString(std::string("reference:\n  table: ") + table + rows, "w.yaml")) << table;
  ExpectError("reference:\n  table: V" + rows, 2, 10,
              "reference.table: unknown value 'V' (expected one of: I, II, III, IV)");
  ExpectError("reference:\n  table: \"\"" + rows, 2, 10, "reference.table: unknown value ''");
}

TEST(WorldLoaderKeyForms, TooLongNamesSayTooLong) {
  const std::string longest(255, 'a'), too_long(256, 'a');
  EXPECT_EQ(LoadWorldFromString("name: " + longest + "\n", "w.yaml").name, longest);
  ExpectError("name: " + too_long + "\n", 1, 7, "...' is too long: 256 characters, at most 255");
  ExpectError("planners:\n  " + too_long + ": {type: astar}\n", 2, 3,
              "planner name 'aaaa");
  ExpectError("planners:\n  " + too_long + ": {type: astar}\n", 2, 3, "...' is too long: 256 characters, at most 255");
}

// Nothing is silently ignored: the random obstacles' keys beside a list.
TEST(WorldLoaderKeyForms, RandomObstacleKeysBesideAListAreErrors) {
  EXPECT_NO_THROW(LoadWorldFromString("obstacles:\n  radius: 2\n  list: [{position: [50, 50]}]\n", "w.yaml"));
  ExpectError("obstacles:\n  list: [{position: [50, 50]}]\n  max_speed: 2\n", 3, 3,
              "obstacles.max_speed applies to random obstacles (count) only and has no effect beside obstacles.list");
  ExpectError("obstacles:\n  speed: uniform\n  list: []\n", 2, 3, "obstacles.speed applies to random obstacles");
  ExpectError("obstacles:\n  list: []\n  spawn_clearance: 1\n", 3, 3,
              "obstacles.spawn_clearance applies to random obstacles");
}

TEST(WorldLoaderErrors, Documents) {
  ExpectError("robot: {start: [1, 1]\n", 2, 1, "YAML syntax");
  ExpectError("", 0, 0, "the world file is empty");
  ExpectError("# only a comment\n", 0, 0, "the world file is empty");
  ExpectError("just text\n", 1, 1, "expected a map of keys, got 'just text'");
  ExpectError("name: a\n---\nname: b\n", 3, 1, "holds one YAML document");
  ExpectError(std::string("name: a\0b\n", 10), 1, 8, "byte 0x00 is not printable UTF-8 text");
  ExpectError("name: \xC3\x28\n", 1, 7, "byte 0xC3");
  ExpectError("? [a, b]\n: 1\n", 1, 3, "keys must be plain names");
  ExpectError("runs: &x 3\nmax_ticks: *x\nrunz: 1\n", 3, 1, "did you mean 'runs'?");  // aliases parse
}

// Found by fuzz/world_loader_fuzzer: yaml-cpp 0.7's LoadAll never returned on
// a token no rule consumes (yaml-cpp issue #1040).
TEST(WorldLoaderErrors, StrayTokenIsAnErrorNotAHang) {
  ExpectError(",", 1, 1, "YAML syntax: unexpected ','");
  ExpectError("  ,\n", 1, 3, "YAML syntax: unexpected ','");
  ExpectError("!,\n", 1, 2, "YAML syntax: unexpected ','");
  ExpectError("[a]\n,\n", 2, 1, "YAML syntax: unexpected ','");
  ExpectError("a: 1\n---\n,\n", 3, 1, "YAML syntax: unexpected ','");
}

TEST(WorldLoaderErrors, MessageFormatAndMap) {
  try {
    LoadWorldFromString("obstacles:\n  raduis: 2\n", "w.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "w.yaml:2:3: error: unknown key 'raduis' in obstacles; did you mean 'radius'?");
  }
  ExpectError("arena: {map: no/such.map}\n", 1, 14, "arena.map: cannot read map file 'no/such.map'");
  EXPECT_THROW(LoadWorld("/nonexistent/dir/world.yaml"), InputError);
  EXPECT_THROW(LoadWorld(DYNAV_SOURCE_DIR), InputError);  // a folder
}

}  // namespace
}  // namespace dynav
