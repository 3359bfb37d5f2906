// The holonomic and unicycle robots (robot.model): keys, limits, exact
// motion and crashes along the arc (docs/MODEL.md, "Continuous robots").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "collision/swept_arc.h"
#include "dynav/input_error.h"
#include "dynav/simulation.h"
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
         "  dwa: {type: dwa}\n";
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

}  // namespace
}  // namespace dynav
