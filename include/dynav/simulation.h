// Simulating one run of one planner in a world (SPEC section 2).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynav/cost_layer.h"
#include "dynav/model.h"
#include "dynav/planner.h"
#include "dynav/planning_grid.h"
#include "dynav/run_record.h"
#include "dynav/sensor_view.h"
#include "dynav/world_def.h"

namespace dynav {

// One body at one instant of a tick: substep 0 is the start of the tick,
// substep s the end of the s-th Box2D step.
struct BodySample {
  int substep = 0;
  bool is_robot = false;
  int id = 0;  // obstacle index; 0 for the robot
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();  // units per tick
  double radius = 0.0;
  // A continuous robot's heading, radians from +x (TickView::robot_heading):
  // a unicycle's pose; a holonomic robot's velocity direction, kept through
  // a stop and towards the goal before it moves. 0 otherwise.
  double heading = 0.0;
};

// What one tick did, shown to a RunObserver once the tick is over. The
// pointers are valid only during the call.
struct TickView {
  int tick = 0;
  Cell robot_cell;  // at the start of the tick
  const PlanOutput* plan = nullptr;
  const PlanningGrid* grid = nullptr;
  const CostLayer* cost = nullptr;
  // Robot then obstacles, for substeps 0..substeps.
  const std::vector<BodySample>* samples = nullptr;
  // Whether the robot's samples carry a heading (a continuous robot's).
  bool robot_heading = false;
  // The tick's sensing (dynav/sensor_view.h).
  const SensorView* sensor = nullptr;
};

// Watches a run tick by tick (traces, frames). Runs without one pay nothing.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnTick(const TickView& view) = 0;
  virtual void OnRunEnd(const RunRecord& /*record*/) {}
};

class ObstacleCourse;  // one run's obstacle motion (src/sim/obstacle_course.h)

// The initial obstacles of run run_index: the world's explicit list, or
// random placement seeded by RunSeed(world.seed, run_index) (SPEC section 1).
// Throws InputError when random placement finds no room.
std::vector<ObstacleSpec> PlaceObstacles(const WorldDef& world, int run_index);

// The mutable state of one run (docs/EMBEDDING.md), the data beside the
// world's compiled Model (dynav/model.h), which it shares: the Simulation
// owns what changes as the run goes: the obstacles' course (simulated once,
// the same for every planner of the run), the planning grid, the tick, the
// robot and the record.
//
// At every tick the robot has sensed the obstacles (sensed()) and the grid
// holds the static cells and those obstacles' margins; a planner reads both
// and Step(command) moves the robot while the obstacles move, then senses
// the next tick. Step(c) is Advance(c) then Sense(): callers that watch a
// tick as it was planned (traces, frames) call the two apart.
class Simulation {
 public:
  // Run run_index of the compiled world, sensed with planner's sensing
  // radius and marked with its safety margin; planner.name names the run in
  // its record. Throws InputError when random placement finds no room.
  // course, when given, is the run's course shared with the run's other
  // planners (RunBatch's); by default the Simulation simulates its own.
  Simulation(std::shared_ptr<const Model> model, const PlannerDef& planner, int run_index,
             std::shared_ptr<ObstacleCourse> course = nullptr);
  // The same with world compiled for this Simulation alone (without the
  // space-time tables: Model::Compile(world, false)); world need not
  // outlive it. Many runs of one world share one Model instead.
  Simulation(const WorldDef& world, const PlannerDef& planner, int run_index);
  ~Simulation();
  // Starts run run_index afresh, with the same model and planner: the state
  // is what a new Simulation of that run has.
  void Reset(int run_index);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const WorldDef& world() const;  // model().world()
  const Model& model() const;
  const PlannerDef& planner() const;
  // Whether the run has ended (reached, crashed, timed out or invalid).
  bool done() const;
  int tick() const;  // the tick about to be played; ticks played so far
  const RobotState& robot() const;
  Cell goal() const;
  // This tick's sensed obstacles and planning grid.
  const std::vector<SensedObstacle>& sensed() const;
  // A lidar's ranges as this tick's planner input gets them (latency
  // applied; robot.sensor.beams of them, none before the first reading
  // arrives or for another sensor type).
  const std::vector<double>& scan() const;
  // This tick's sensing, for frames (valid until the next Sense()).
  SensorView sensor_view() const;
  const PlanningGrid& grid() const;
  // The record so far; complete (outcome, iterations) once done().
  const RunRecord& record() const;
  // What the planner of this run is told before its first Plan: the world,
  // the run and the run's obstacle course (the oracle's truth).
  RunContext run_context();

  // Plays one tick with command and senses the next. Returns done(). Must
  // not be called once done. A command outside the robot's limits (|vx| or
  // |vy| > max_speed) ends the run as Outcome::kInvalid without moving the
  // robot; record().message then names planner, run, tick and command.
  bool Step(MoveCommand command);
  // Why command would end this tick's run invalid (outside the robot's
  // limits: "speed 1.5 above max_speed 1", ...), or "" when it is within
  // them: the check Advance makes, for callers that refuse a command
  // instead of playing it (Python's Simulation.step).
  std::string CommandProblem(const MoveCommand& command) const;
  // The command nearest wanted that keeps the robot's limits now (for a
  // continuous robot: the last command moved towards it by at most
  // max_accel, and max_alpha, then capped at max_speed, and max_omega;
  // docs/EMBEDDING.md, "Env"), for callers that take any request and play
  // what the robot can do.
  MoveCommand ReachableCommand(const MoveCommand& wanted) const;
  // Step's first half: the move, the obstacles' motion and the collision
  // test. When samples is not null it receives the robot and the obstacles
  // at every substep (BodySample). grid() and sensed() still show the tick
  // just played until Sense().
  void Advance(MoveCommand command, std::vector<BodySample>* samples = nullptr);
  // Step's second half: senses and rasterizes the next tick (nothing once
  // done).
  void Sense();

 private:
  void Start(std::shared_ptr<const Model> model, const PlannerDef& planner, int run_index,
             std::shared_ptr<ObstacleCourse> course);
  void AdvanceContinuous(const MoveCommand& command, std::vector<BodySample>* samples);
  struct State;
  std::unique_ptr<State> state_;
};

// Simulates run run_index of world with planner until the robot reaches the
// goal, crashes, times out or is commanded outside its limits. Every planner meets the same initial world for
// the same run index. factory builds the planner (CreatePlanner when empty).
RunRecord SimulateRun(const WorldDef& world, const PlannerDef& planner, int run_index,
                      RunObserver* observer = nullptr, const PlannerFactory& factory = {});
// The same with a planner the caller built (it is used for this run only).
RunRecord SimulateRun(const WorldDef& world, const PlannerDef& planner_def, Planner* planner,
                      int run_index, RunObserver* observer = nullptr);
// Both with the world compiled once (dynav/model.h) and, optionally, the
// run's course shared with its other planners: what RunBatch does.
RunRecord SimulateRun(std::shared_ptr<const Model> model, const PlannerDef& planner, int run_index,
                      RunObserver* observer = nullptr, const PlannerFactory& factory = {},
                      std::shared_ptr<ObstacleCourse> course = nullptr);
RunRecord SimulateRun(std::shared_ptr<const Model> model, const PlannerDef& planner_def, Planner* planner,
                      int run_index, RunObserver* observer = nullptr, std::shared_ptr<ObstacleCourse> course = nullptr);

}  // namespace dynav
