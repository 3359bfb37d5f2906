// The holonomic and unicycle robots (robot.model): keys, limits, exact
// motion and crashes along the arc (docs/MODEL.md, "Continuous robots").
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "collision/robot_motion.h"
#include "collision/swept_arc.h"
#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "dynav/trace_csv.h"
#include "dynav/validate_world.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "plan/path_tracker.h"

namespace dynav {
namespace {


std::string World(const std::string& robot, const std::string& obstacles = "{count: 0}") {
  return "name: k\nseed: 3\nmax_ticks: 50\narena: {width: 20, height: 20}\n"
         "robot: " + robot + "\nobstacles: " + obstacles +
         "\nplanners:\n  A: {type: astar}\n  B: {type: astar-apf}\n  orca: {type: orca}\n  sf: {type: social-force}\n"
         "  dwa: {type: dwa}\n  apf: {type: apf}\n";
}

WorldDef Load(const std::string& text) { return LoadWorldFromString(text, "k.yaml"); }

TEST(ContinuousRobotTest, KeysReadWriteBackAndValidate) {
  const WorldDef w = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15], max_speed: 1.5, "
                                "max_accel: 0.25, max_omega: 0.75, max_alpha: 0.5, heading: 1}"));
  const KinematicsDef& k = w.robot.kinematics;
  EXPECT_EQ(k.model, RobotModel::kUnicycle);
  EXPECT_EQ(k.max_speed, 1.5);
  EXPECT_EQ(w.robot.max_speed, 2);  // the grid planners' local map: the ceiling
  EXPECT_EQ(k.max_accel, 0.25);
  EXPECT_EQ(k.max_omega, 0.75);
  EXPECT_EQ(k.heading, 1.0);
  EXPECT_NO_THROW(ValidateWorld(w));
  const WorldDef back = LoadWorldFromString(FormatWorldYaml(w), "back.yaml");
  EXPECT_EQ(back.robot.kinematics.model, RobotModel::kUnicycle);
  EXPECT_EQ(back.robot.kinematics.max_alpha, 0.5);
  EXPECT_EQ(back.robot.kinematics.heading, 1.0);
  EXPECT_EQ(FormatWorldYaml(back), FormatWorldYaml(w));
  // A grid world writes no model key at all.
  const WorldDef grid = Load(World("{start: [5, 5], goal: [15, 15]}"));
  EXPECT_EQ(FormatWorldYaml(grid).find("model"), std::string::npos);
}

TEST(ContinuousRobotTest, KeysOfAnotherModelAreErrorsAtTheKey) {
  try {
    Load(World("{model: holonomic, start: [5, 5], goal: [15, 15], max_omega: 1}"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("robot.max_omega applies to model unicycle only"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Load(World("{start: [5, 5], goal: [15, 15], max_accel: 1}")), InputError);
  EXPECT_THROW(Load(World("{model: unicycle, start: [5, 5], goal: [15, 15], max_omega: 4}")), InputError);
  EXPECT_THROW(Load(World("{model: holonomic, start: [5, 5], goal: [15, 15], max_speed: 0}")), InputError);
  EXPECT_THROW(Load(World("{model: skateboard, start: [5, 5], goal: [15, 15]}")), InputError);
  WorldDef w = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15]}"));
  w.robot.kinematics.max_omega = 5;
  EXPECT_THROW(ValidateWorld(w), InputError);
}

TEST(ContinuousRobotTest, CommandsBeyondTheLimitsEndTheRunInvalid) {
  const WorldDef h = Load(World("{model: holonomic, start: [5, 5], goal: [15, 15], max_speed: 1, max_accel: 0.5}"));
  {
    Simulation sim(h, h.planners[0], 0);
    sim.Step(MoveCommand::Velocity(Vec2(0.3, 0.4)));  // |u| 0.5, change 0.5
    EXPECT_FALSE(sim.done());
    EXPECT_NEAR((sim.robot().position - Vec2(5.8, 5.9)).norm(), 0.0, 1e-12);
    sim.Step(MoveCommand::Velocity(Vec2(0.6, 0.8)));  // change 0.5: still inside
    EXPECT_FALSE(sim.done());
    sim.Step(MoveCommand::Velocity(Vec2(-0.6, 0.8)));  // change 1.2
    EXPECT_EQ(sim.record().outcome, Outcome::kInvalid);
    EXPECT_NE(sim.record().message.find("max_accel"), std::string::npos) << sim.record().message;
    EXPECT_EQ(sim.record().moves, 2);
  }
  {
    Simulation sim(h, h.planners[0], 0);
    sim.Step(MoveCommand::Velocity(Vec2(0.5, 0.0)));
    sim.Step(MoveCommand::Velocity(Vec2(1.0, 0.1)));  // |u| > 1
    EXPECT_EQ(sim.record().outcome, Outcome::kInvalid);
  }
  const WorldDef u = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15], max_speed: 1, max_accel: 0.5, "
                                "max_omega: 1, max_alpha: 0.5}"));
  for (const MoveCommand& bad : {MoveCommand{1, 0}, MoveCommand::Twist(0.6, 0.0), MoveCommand::Twist(0.0, 0.6),
                                 MoveCommand::Twist(NAN, 0.0)}) {
    Simulation sim(u, u.planners[0], 0);
    sim.Step(bad);
    EXPECT_EQ(sim.record().outcome, Outcome::kInvalid);
    EXPECT_EQ(sim.record().moves, 0);
  }
}

TEST(ContinuousRobotTest, UnicycleFollowsItsArcExactly) {
  const WorldDef w = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15], max_speed: 2, max_accel: 2, "
                                "max_omega: 3.14159, max_alpha: 6, heading: 0}"));
  Simulation sim(w, w.planners[0], 0);
  EXPECT_EQ(sim.robot().heading, 0.0);
  // A quarter circle of radius 1 about (5.5, 6.5): from (5.5, 5.5) to (6.5, 6.5).
  sim.Step(MoveCommand::Twist(M_PI / 2, M_PI / 2));
  EXPECT_NEAR((sim.robot().position - Vec2(6.5, 6.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(sim.robot().heading, M_PI / 2, 1e-12);
  EXPECT_EQ(sim.robot().cell, (Cell{6, 6}));
  EXPECT_NEAR(sim.record().distance, M_PI / 2, 1e-12);
  // The default heading points at the goal.
  const WorldDef g = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15]}"));
  EXPECT_NEAR(Simulation(g, g.planners[0], 0).robot().heading, M_PI / 4, 1e-12);
}

// Jerk and angular effort of commanded motions worked by hand
// (docs/STATISTICS.md, "Motion of continuous robots").
TEST(ContinuousRobotTest, JerkAndAngularEffortOfAHolonomicRun) {
  const WorldDef h = Load(World("{model: holonomic, start: [5, 5], goal: [15, 15], max_speed: 1, max_accel: 0.5}"));
  Simulation sim(h, h.planners[0], 0);
  EXPECT_TRUE(sim.record().has_motion);
  // Velocities u0..u4 = (.5, 0), (.5, .5), (0, .5), (0, 0) (a wait), (0, .5),
  // each within max_accel 0.5 of the last; u-1 = u-2 = 0 (standing).
  // j_k = u_k - 2 u_k-1 + u_k-2:
  //   j0 = (.5, 0)                       |j0| = 0.5
  //   j1 = (.5, .5) - (1, 0)  = (-.5, .5) |j1| = sqrt(.5)
  //   j2 = (0, .5) - (1, 1) + (.5, 0) = (-.5, -.5)  sqrt(.5)
  //   j3 = (0, 0) - (0, 1) + (.5, .5) = (.5, -.5)   sqrt(.5)
  //   j4 = (0, .5) - (0, 0) + (0, .5) = (0, 1)      1
  // mean |j| = (1.5 + 3 sqrt(.5)) / 5. The direction goes 0, pi/4, pi/2,
  // (a stop keeps it), pi/2: an angular effort of pi/2.
  for (const Vec2& u : {Vec2(0.5, 0), Vec2(0.5, 0.5), Vec2(0, 0.5), Vec2(0, 0), Vec2(0, 0.5)})
    sim.Step(MoveCommand::Velocity(u));
  ASSERT_FALSE(sim.done());
  EXPECT_EQ(sim.record().moves, 5);
  EXPECT_NEAR(sim.record().mean_abs_jerk, (1.5 + 3 * std::sqrt(0.5)) / 5, 1e-12);
  EXPECT_NEAR(sim.record().angular_effort, M_PI / 2, 1e-12);
  // A command beyond the limits ends the run and counts in neither.
  sim.Step(MoveCommand::Velocity(Vec2(1, 0)));
  EXPECT_EQ(sim.record().outcome, Outcome::kInvalid);
  EXPECT_NEAR(sim.record().mean_abs_jerk, (1.5 + 3 * std::sqrt(0.5)) / 5, 1e-12);
  EXPECT_NEAR(sim.record().angular_effort, M_PI / 2, 1e-12);
}

TEST(ContinuousRobotTest, JerkAndAngularEffortOfAUnicycleRun) {
  const WorldDef w = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15], max_speed: 1, max_accel: 0.5, "
                                "max_omega: 1, max_alpha: 0.5, heading: 0}"));
  Simulation sim(w, w.planners[0], 0);
  // Turning in place by 0.5, 1 and 0.5 radians moves the centre nowhere (no
  // jerk) but turns 2 radians; then the twist (0.5, 0.5) drives the chord
  // of an arc, 2 sin(0.25) long (p(1) - p = v sinc(omega / 2) along
  // theta + omega / 2), after three standing ticks: j3 = d3, so the mean
  // |j| over four moves is 2 sin(0.25) / 4 and the effort 2.5 radians.
  for (double omega : {0.5, 1.0, 0.5}) sim.Step(MoveCommand::Twist(0.0, omega));
  EXPECT_EQ(sim.record().mean_abs_jerk, 0.0);
  EXPECT_NEAR(sim.record().angular_effort, 2.0, 1e-12);
  sim.Step(MoveCommand::Twist(0.5, 0.5));
  ASSERT_FALSE(sim.done());
  EXPECT_NEAR(sim.record().mean_abs_jerk, 2 * std::sin(0.25) / 4, 1e-12);
  EXPECT_NEAR(sim.record().angular_effort, 2.5, 1e-12);
  // Negative turns count by their size.
  sim.Step(MoveCommand::Twist(0.5, 0.0));
  EXPECT_NEAR(sim.record().angular_effort, 2.5, 1e-12);
  sim.Step(MoveCommand::Twist(0.5, -0.5));
  EXPECT_NEAR(sim.record().angular_effort, 3.0, 1e-12);
  // The grid robot has no motion columns.
  const WorldDef g = Load(World("{start: [5, 5], goal: [15, 15]}"));
  EXPECT_FALSE(Simulation(g, g.planners[0], 0).record().has_motion);
}

// The rows of a trace.csv text, split at commas (empty fields kept).
std::vector<std::vector<std::string>> TraceRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    std::vector<std::string> fields;
    const std::string line = text.substr(start, end - start);
    size_t from = 0;
    for (size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1)
      fields.push_back(line.substr(from, comma - from));
    fields.push_back(line.substr(from));
    rows.push_back(fields);
  }
  return rows;
}

TEST(ContinuousRobotTest, TraceCarriesTheHeadingFromWhichTheMetricsFollow) {
  // Heading away from the goal: pure pursuit first turns the robot round.
  const WorldDef w = Load(World("{model: unicycle, start: [5, 5], goal: [15, 15], heading: 3}"));
  BatchResult result;
  result.observers.push_back(std::make_unique<TraceCsvWriter>("A", 0));
  const RunRecord record = SimulateRun(w, w.planners[0], 0, result.observers.back().get());
  ASSERT_EQ(record.outcome, Outcome::kReached);
  const auto rows = TraceRows(TraceCsvText(result));
  ASSERT_EQ(rows[0].size(), 12u);
  EXPECT_EQ(rows[0].back(), "heading");
  // Robot rows: the heading at every substep; the chord between two samples
  // of an arc lies along their mean heading.
  std::vector<Vec2> position;
  std::vector<double> heading;
  std::vector<Vec2> tick_end = {Vec2(5.5, 5.5)};
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 12u) << i;
    if (rows[i][4] != "robot") {
      EXPECT_EQ(rows[i][11], "") << i;
      continue;
    }
    const Vec2 p(std::stod(rows[i][6]), std::stod(rows[i][7]));
    const double theta = std::stod(rows[i][11]);
    if (rows[i][3] != "0") {
      const Vec2 chord = p - position.back();
      if (chord.norm() > 1e-3)
        EXPECT_NEAR(WrapAngle(std::atan2(chord.y(), chord.x()) -
                              (heading.back() + WrapAngle(theta - heading.back()) / 2)), 0.0, 1e-6) << i;
      if (std::stoi(rows[i][3]) == w.physics.substeps) tick_end.push_back(p);
    }
    position.push_back(p);
    heading.push_back(theta);
  }
  EXPECT_NEAR(heading.front(), 3.0, 1e-9);
  // The angular effort is the heading's total turning, the jerk the third
  // difference of the tick ends (docs/STATISTICS.md).
  double effort = 0.0;
  for (size_t i = 1; i < heading.size(); ++i) effort += std::abs(WrapAngle(heading[i] - heading[i - 1]));
  EXPECT_GT(record.angular_effort, 2.0);
  EXPECT_NEAR(effort, record.angular_effort, 1e-6);
  ASSERT_EQ(tick_end.size(), static_cast<size_t>(record.moves) + 1);
  double jerk = 0.0;
  const auto at = [&](int k) { return tick_end[std::max(k, 0)]; };
  for (int k = 0; k < record.moves; ++k) jerk += (at(k + 1) - 3 * at(k) + 3 * at(k - 1) - at(k - 2)).norm();
  EXPECT_NEAR(jerk / record.moves, record.mean_abs_jerk, 1e-6);
  // A grid robot's trace is the paper's: eleven columns.
  const WorldDef g = Load(World("{start: [5, 5], goal: [15, 15]}"));
  BatchResult grid;
  grid.observers.push_back(std::make_unique<TraceCsvWriter>("A", 0));
  SimulateRun(g, g.planners[0], 0, grid.observers.back().get());
  const std::string grid_text = TraceCsvText(grid);
  EXPECT_EQ(grid_text.substr(0, grid_text.find('\n') + 1), kTraceCsvHeader);
  for (const auto& row : TraceRows(grid_text)) ASSERT_EQ(row.size(), 11u);
  // Merged with a batch that ran nothing new, the heading header stays.
  EXPECT_EQ(MergeTraceCsv(TraceCsvText(result), kTraceCsvHeader, {"A"}), TraceCsvText(result));
}

TEST(ContinuousRobotTest, CrashInsideTheArcThatTheEndsMiss) {
  // The half circle about (5.5, 6.5) from (5.5, 5.5) passes (6.5, 6.5) at
  // t = 1/2; a standing obstacle of radius 0.2 at (7.1, 6.5) is 0.6 from it
  // (contact 0.7), but 1.89 from both ends of the tick.
  const std::string robot = "{model: unicycle, start: [5, 5], goal: [15, 15], max_speed: 4, max_accel: 4, "
                            "max_omega: 3.14159265, max_alpha: 6.2, heading: 0}";
  const WorldDef w = Load(World(robot, "{list: [{position: [7.1, 6.5], velocity: [0, 0], radius: 0.2}]}"));
  Simulation sim(w, w.planners[0], 0);
  sim.Step(MoveCommand::Twist(3.14159265, 3.14159265));
  EXPECT_EQ(sim.record().outcome, Outcome::kCrashed);
  EXPECT_EQ(sim.record().hit, 0);
  EXPECT_GT(sim.record().crash_time, 0.2);
  EXPECT_LT(sim.record().crash_time, 0.5);
  // Moved clear of it, the same arc completes.
  const WorldDef clear = Load(World(robot, "{list: [{position: [7.3, 6.5], velocity: [0, 0], radius: 0.2}]}"));
  Simulation ok(clear, clear.planners[0], 0);
  ok.Step(MoveCommand::Twist(3.14159265, 3.14159265));
  EXPECT_FALSE(ok.done());
  EXPECT_NEAR(ok.record().min_clearance, 0.8 - 0.7, 1e-6);
}

TEST(ContinuousRobotTest, PlannersReachTheGoalOfAnOpenArena) {
  for (const std::string model : {"holonomic", "unicycle"}) {
    const std::string heading = model == std::string("unicycle") ? ", heading: 3" : "";
    const WorldDef w = Load(World("{model: " + model + ", start: [2, 3], goal: [17, 12], max_speed: 1" + heading + "}"));
    for (const PlannerDef& p : w.planners) {
      const RunRecord r = SimulateRun(w, p, 0);
      EXPECT_EQ(r.outcome, Outcome::kReached) << model << " " << p.name << " " << r.message;
      // No shorter than the straight line less the goal tolerance.
      EXPECT_GT(r.distance, (Vec2(17, 12) - Vec2(2, 3)).norm() - 1.0 - 1e-9);
    }
  }
}

TEST(ContinuousRobotTest, StoppingSpeedStopsWithinTheGap) {
  for (double a : {0.1, 0.5, 2.0})
    for (double gap : {0.0, 0.3, 1.0, 7.0}) {
      double v = StoppingSpeed(gap, a), travelled = 0.0;
      while (v > 0) travelled += v, v -= a;
      EXPECT_LE(travelled, gap + 1e-9) << a << " " << gap;
    }
}

// A unicycle following a path that runs into the arena's bottom side and
// along it (the shape B's repulsion gives paths near the border) never
// touches the border from a state that can still brake to a stop short of
// it: 2000 random starts, each followed for 80 ticks and swept exactly
// against the border every tick. The cap it replaced (the per-axis
// StoppingSpeed applied along the heading at the tick's start) hit the
// border in trial 235 of them (and B in 49 to 76 runs of 500 of the
// unicycle worlds).
TEST(ContinuousRobotTest, UnicycleTrackingStopsShortOfTheBorder) {
  constexpr int kSide = 30;
  const PlanningGrid grid(kSide, kSide);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int safe_starts = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    RobotState robot;
    robot.radius = 0.5;
    robot.kinematics.model = RobotModel::kUnicycle;
    robot.kinematics.max_speed = 1.0 + unit(rng);
    robot.kinematics.max_accel = 0.2 + 0.6 * unit(rng);
    robot.kinematics.max_omega = 0.5 + 0.5 * unit(rng);
    robot.kinematics.max_alpha = 0.2 + 0.4 * unit(rng);
    robot.position = Vec2(5.0 + 5.0 * unit(rng), 1.2 + 6.0 * unit(rng));
    robot.heading = -3.14159 * unit(rng);  // pointing down, somewhere
    robot.speed = robot.kinematics.max_speed * unit(rng);
    robot.omega = robot.kinematics.max_omega * (2.0 * unit(rng) - 1.0);
    robot.cell = CellAt(robot.position);
    if (!StopsShortOfTheBorder(grid, robot, LimitedTwist(robot, 0.0, 0.0))) continue;  // already doomed
    ++safe_starts;
    for (int tick = 0; tick < 80; ++tick) {
      // Straight down to the bottom row, then along it to the right.
      std::vector<Cell> path;
      for (int y = robot.cell.y; y >= 0; --y) path.push_back(Cell{robot.cell.x, y});
      for (int x = robot.cell.x + 1; x < kSide; ++x) path.push_back(Cell{x, 0});
      const MoveCommand command = TrackPath(grid, robot, path);
      ASSERT_EQ(ContinuousCommandProblem(robot, command), "") << trial << " " << tick;
      const Arc arc = ContinuousPath(robot, command);
      const SweptHit hit = SweepArcStatic(arc, robot.radius, kSide, kSide, [](int, int) { return false; });
      ASSERT_FALSE(hit.hit) << "trial " << trial << " tick " << tick << " at (" << robot.position.x() << ", "
                            << robot.position.y() << ") heading " << robot.heading << " speed " << robot.speed;
      FinishContinuousMove(arc, command, &robot);
    }
  }
  EXPECT_GT(safe_starts, 500);
}

}  // namespace
}  // namespace dynav
