// The tick loop: sense, rasterize, plan, act, collide, record.
#include "dynav/simulation.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

#include "collision/swept_box.h"
#include "collision/swept_circle.h"
#include "grid/inflation.h"
#include "grid/rasterizer.h"
#include "physics/physics_world.h"
#include "sim/energy_guard.h"
#include "sim/random.h"

namespace dynav {
namespace {

bool AtGoal(const WorldDef& world, Cell cell) {
  const RobotDef& robot = world.robot;
  return cell == robot.goal ||
         (CellCentre(cell) - CellCentre(robot.goal)).norm() < robot.EffectiveGoalTolerance();
}

// Obstacles whose disk comes within sensing_radius of the robot's centre.
void Sense(const std::vector<ObstacleState>& obstacles, const Vec2& robot_centre,
           double sensing_radius, std::vector<SensedObstacle>* sensed) {
  sensed->clear();
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    if ((o.position - robot_centre).norm() - o.radius < sensing_radius)
      sensed->push_back(SensedObstacle{static_cast<int>(i), o.position, o.velocity, o.radius});
  }
}

void AppendSamples(int substep, const Vec2& robot_position, const Vec2& robot_velocity,
                   double robot_radius, const std::vector<ObstacleState>& obstacles,
                   std::vector<BodySample>* samples) {
  samples->push_back(BodySample{substep, true, 0, robot_position, robot_velocity, robot_radius});
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    samples->push_back(BodySample{substep, false, static_cast<int>(i), o.position, o.velocity, o.radius});
  }
}

// Running mean and maximum of the planning time.
struct PlanTimer {
  double total_us = 0.0;
  double max_us = 0.0;
  int count = 0;
  void Add(double us) {
    total_us += us;
    max_us = std::max(max_us, us);
    ++count;
  }
};

}  // namespace

RunRecord SimulateRun(const WorldDef& world, const PlannerDef& planner_def, int run_index,
                      RunObserver* observer) {
  RunRecord record;
  record.world = world.name;
  record.planner = planner_def.name;
  record.run = run_index;
  record.seed = RunSeed(world.seed, static_cast<std::uint64_t>(run_index));

  PhysicsWorld physics(world, PlaceObstacles(world, run_index));
  std::unique_ptr<Planner> planner = CreatePlanner(planner_def);
  PlanningGrid grid(world.arena.width, world.arena.height);
  grid.ResetToStatic(world.arena.blocked);
  InflateStatic(world.robot.radius, &grid);
  CostLayer cost(grid.size());
  const int substeps = world.physics.substeps;
  const double dt = 1.0 / substeps;
  const double margin = world.robot.radius + planner_def.safety_margin;
  const ArenaDef& arena = world.arena;
  const auto is_static = [&arena](int x, int y) { return arena.IsBlocked(Cell{x, y}); };
  const double initial_energy = physics.ObstacleKineticEnergy();

  RobotState robot{world.robot.start, world.robot.max_speed, world.robot.radius};
  std::vector<ObstacleState> before, after;
  std::vector<SensedObstacle> sensed;
  std::vector<BodySample> samples;
  PlanTimer timer;
  Outcome outcome = Outcome::kTimeout;
  if (AtGoal(world, robot.cell)) outcome = Outcome::kReached;

  for (int tick = 0; tick < world.max_ticks && outcome == Outcome::kTimeout; ++tick) {
    const Vec2 p = CellCentre(robot.cell);

    // Sense: the obstacles at the start of the tick.
    physics.GetObstacles(&before);
    Sense(before, p, planner_def.sensing_radius, &sensed);

    // Rasterize: static cells, then the sensed obstacles with their margins.
    // Only last tick's marks are cleared: a full reset costs O(cells).
    grid.ClearObstacles();
    RasterizeObstacles(sensed, margin, &grid);

    // Plan.
    const auto plan_start = std::chrono::steady_clock::now();
    const PlanOutput plan = planner->Plan(grid, robot, sensed, world.robot.goal, &cost);
    timer.Add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - plan_start).count());
    if (plan.repulsion_active) ++record.repulsion_ticks;
    const Vec2 v(plan.command.vx, plan.command.vy);
    assert(std::abs(plan.command.vx) <= robot.max_speed && std::abs(plan.command.vy) <= robot.max_speed);

    // Act and collide: the robot moves from p to p + v while Box2D steps the
    // obstacles; each substep is swept exactly against every obstacle, and
    // the whole move against the static cells and the border.
    if (observer != nullptr) {
      samples.clear();
      AppendSamples(0, p, v, robot.radius, before, &samples);
    }
    const SweptHit wall = SweepDiskStatic(p, p + v, robot.radius, arena.width, arena.height, is_static);
    double first_contact = -1.0;  // ticks since the run began
    for (int s = 0; s < substeps; ++s) {
      double substep_contact = 2.0;  // fraction of the tick; > 1 means none
      int substep_hit = RunRecord::kHitNone;
      const Vec2 robot_from = p + v * (double(s) / substeps);
      const Vec2 robot_to = p + v * (double(s + 1) / substeps);
      physics.SetRobot(robot_from, v);
      physics.Step(dt);
      physics.GetObstacles(&after);
      double substep_min_distance = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < after.size() && first_contact < 0.0; ++i) {
        const double contact = after[i].radius + robot.radius;
        const SweptContact c =
            SweepCircles(robot_from, robot_to, before[i].position, after[i].position, contact);
        substep_min_distance = std::min(substep_min_distance, c.min_distance - contact);
        if (c.hit && (s + c.time) / substeps < substep_contact) {
          substep_contact = (s + c.time) / substeps;
          substep_hit = static_cast<int>(i);
        }
      }
      if (wall.hit && wall.time <= double(s + 1) / substeps && wall.time < substep_contact) {
        substep_contact = wall.time;
        substep_hit = RunRecord::kHitStatic;
      }
      if (first_contact < 0.0) {
        record.min_clearance = std::min(record.min_clearance, substep_min_distance);
        if (substep_contact <= 1.0) {
          first_contact = tick + substep_contact;
          record.hit = substep_hit;
        }
      }
      if (observer != nullptr) AppendSamples(s + 1, robot_to, v, robot.radius, after, &samples);
      std::swap(before, after);
    }
    CheckObstacleEnergy(initial_energy, physics.ObstacleKineticEnergy(), [&] {
      return "world " + world.name + ", planner " + planner_def.name + ", run " +
             std::to_string(run_index) + ", tick " + std::to_string(tick);
    });
    physics.SetRobot(p + v, Vec2::Zero());
    record.ticks = tick + 1;

    if (observer != nullptr) {
      TickView view;
      view.tick = tick;
      view.robot_cell = robot.cell;
      view.plan = &plan;
      view.grid = &grid;
      view.cost = &cost;
      view.samples = &samples;
      observer->OnTick(view);
    }

    if (first_contact >= 0.0) {
      // The crashing move counts in neither moves nor distance.
      record.crash_time = first_contact;
      // The disks touch at an obstacle contact; after a static one the
      // clearance stands as measured (to the end of the crashing substep).
      if (record.hit != RunRecord::kHitStatic) record.min_clearance = 0.0;
      outcome = Outcome::kCrashed;
      break;
    }
    ++record.moves;
    record.distance += v.norm();
    robot.cell = Cell{robot.cell.x + plan.command.vx, robot.cell.y + plan.command.vy};
    if (AtGoal(world, robot.cell)) outcome = Outcome::kReached;
  }

  record.outcome = outcome;
  record.crashed = outcome == Outcome::kCrashed ? 1 : 0;
  record.iterations = record.moves + (outcome == Outcome::kReached ? 2 : 1);
  if (timer.count > 0) {
    record.plan_us_mean = timer.total_us / timer.count;
    record.plan_us_max = timer.max_us;
  }
  if (observer != nullptr) observer->OnRunEnd(record);
  return record;
}

}  // namespace dynav
