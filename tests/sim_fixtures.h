// Worlds built in code for the simulation tests: one place for the scenes
// that several test files share.
#pragma once

#include <gtest/gtest.h>

#include "dynav/run_record.h"
#include "dynav/world_def.h"
#include "plan/apf_planner.h"

namespace dynav::testing {

// The paper's arena: 100 x 100, start (1,1), goal (98,98), planners A and B
// with the paper worlds' shared parameters, no obstacles.
inline WorldDef OpenArena(int robot_speed = 1) {
  WorldDef world;
  world.name = "test-open";
  world.source_path = "test-open.yaml";
  world.robot.max_speed = robot_speed;
  world.obstacles.count = 0;
  PlannerDef a;
  a.name = "A";
  a.type = "astar";
  PlannerDef b = a;
  b.name = "B";
  b.type = "astar-apf";
  world.planners = {a, b};
  return world;
}

// A robot driving right along y = 50.5 from cell (10, 50) to (90, 50) that
// senses nothing (so it never swerves), and one obstacle given explicitly.
inline WorldDef CorridorScene(const Vec2& obstacle_position, const Vec2& obstacle_velocity,
                              int substeps = 4) {
  WorldDef world = OpenArena();
  world.name = "test-corridor";
  world.robot.start = Cell{10, 50};
  world.robot.goal = Cell{90, 50};
  world.obstacles.has_list = true;
  world.obstacles.list = {ObstacleSpec{obstacle_position, obstacle_velocity, 1.5}};
  world.physics.substeps = substeps;
  for (PlannerDef& p : world.planners) p.sensing.sensing_radius = 1e-9;
  return world;
}

// The paper's Table I world: 5 obstacles of radius 1.5 at speed 1.
inline WorldDef TableOneLike() {
  WorldDef world = OpenArena();
  world.name = "test-table1";
  world.seed = 7;
  world.obstacles.count = 5;
  return world;
}

// The runs.csv columns (planning time is wall clock and left out).
inline void ExpectSameRun(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.world, b.world);
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.crashed, b.crashed);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.moves, b.moves);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.min_clearance, b.min_clearance);
  EXPECT_EQ(a.crash_time, b.crash_time);
  EXPECT_EQ(a.counters, b.counters);
  EXPECT_EQ(a.hit, b.hit);
}

}  // namespace dynav::testing
