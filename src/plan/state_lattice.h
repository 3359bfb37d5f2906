// Space-time search over a state lattice of a continuous robot's motion
// primitives (Pivtoraiko and Kelly's state lattices), for planners C and O
// when robot.model is holonomic or unicycle. docs/MODEL.md, "Planners C and
// O".
//
// A primitive is one command of a finite set (the lattice's controls) held
// for one tick: a velocity vector for the holonomic robot, a twist (v, omega)
// for the unicycle. From a state whose last command is c the primitives are
// the controls c' that keep the model's limits after c (max_accel,
// max_alpha), so every sequence the search returns is one the simulator
// accepts. Each primitive is integrated exactly (the arc's closed form) from
// the state's exact pose, and tested with the simulator's own swept tests
// (SweepArcStatic, SweepArcCircle per substep) against the obstacle future
// for that tick, with a margin added to the contact distance.
//
// States are merged by a key: the position's bin (`position_bin` units, or
// narrower for a robot whose slowest move is shorter),
// the heading's bin (unicycle; the turn rates are multiples of the bin, so
// headings stay on it), the last control and the tick. The first state
// generated with a key represents it (A* order); the states keep their exact
// pose, so a returned plan, replayed from the start state, is the very
// motion that was tested.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "collision/swept_arc.h"
#include "plan/geodesic_bound.h"
#include "dynav/kinematics.h"
#include "dynav/obstacle_future.h"
#include "dynav/robot_state.h"
#include "dynav/world_def.h"

namespace dynav {

// One command of the lattice: velocity (holonomic) or (speed, omega)
// (unicycle).
struct LatticeControl {
  Vec2 velocity = Vec2::Zero();  // holonomic
  double speed = 0.0;            // unicycle
  double omega = 0.0;            // unicycle
};

// A continuous robot's exact state: what a primitive starts from.
struct LatticePose {
  Vec2 position = Vec2::Zero();
  double heading = 0.0;        // unicycle
  Vec2 velocity = Vec2::Zero();  // holonomic: last velocity (the unicycle's is not kept)
  double speed = 0.0;          // unicycle: last speed
  double omega = 0.0;          // unicycle: last turn rate
};

struct LatticeOptions {
  double position_bin = 0.25;  // units: side of a position bin (narrower for robots whose moves are shorter)
  int directions = 16;         // holonomic velocity directions, unicycle heading bins (at least)
};

struct LatticeQuery {
  LatticePose start;
  int start_tick = 0;  // the future's tick at which the robot is at start
  int horizon = 1;     // ticks searched
  double margin = 0.0; // added to every obstacle contact distance
  // true: A* towards the goal, h the shortest path to the goal region
  // around the static cells over max_speed (admissible), so with weight 1 the first goal state
  // taken off the open list arrives earliest among the plans the keys keep.
  // false (C): h is max(the Euclidean distance, 0.924 x the static
  // 8-connected cost-to-go) over max_speed, a guide along the map, and a
  // state at depth horizon is a goal too, valued horizon + weight h.
  bool exact = true;
  // f = depth + weight h: above 1 the search is greedier (fewer expansions)
  // and the first arrival found may be later than the earliest.
  double weight = 1.0;
  // true: the deepest state is expanded first (least f among equals), so
  // the search finds a plan to the horizon, if one is there, long before
  // best-first would: O's escape when its receding plans end short.
  bool deepest_first = false;
  int max_expansions = 200000;  // then the search stops (LatticePlan::complete false)
};

struct LatticePlan {
  bool reached = false;    // ends in the goal region
  bool complete = true;    // false: query.max_expansions stopped the search
  int ticks = 0;           // primitives in the plan
  std::vector<MoveCommand> commands;
  std::vector<LatticePose> poses;  // ticks + 1, start first
  int expanded = 0;
};

class StateLattice {
 public:
  StateLattice(const WorldDef& world, const LatticeOptions& options);

  // The earliest plan to the goal region within query.horizon ticks (see
  // LatticeQuery::exact); when none is found, the deepest plan, ending
  // where the static cost-to-go is least. extend, when set, is called before
  // a tick is read so the future can be made longer.
  LatticePlan Search(const ObstacleFuture& future, const LatticeQuery& query,
                     const FutureExtender& extend = {});

  // The simulator's robot state at pose, with the world's limits.
  RobotState RobotAt(const LatticePose& pose) const;
  // The path of the robot's centre over the tick under control from pose
  // (the simulator's motion), the end pose, and whether that move is free
  // at future tick `tick`.
  Arc PathOf(const LatticePose& pose, const LatticeControl& control) const;
  LatticePose EndOf(const Arc& path, const LatticeControl& control) const;
  bool MoveIsFree(const ObstacleFuture& future, const Arc& path, int tick, double margin) const;
  bool StaticMoveIsFree(const Arc& path) const;
  // The same, given the move's end (path.At(1.0), which EndOf has already).
  bool StaticMoveIsFree(const Arc& path, const Vec2& end) const;
  bool ObstacleMoveIsFree(const ObstacleFuture& future, const Arc& path, int tick, double margin) const;
  // The same test against the obstacles of `near` only (NearObstacles: the
  // others cannot come within contact of any move of at most max_speed from
  // `from` during the tick).
  bool ObstacleMoveIsFree(const ObstacleFuture& future, const Arc& path, int tick, double margin,
                          const std::vector<int>& near) const;
  void NearObstacles(const ObstacleFuture& future, const Vec2& from, int tick, double margin,
                     std::vector<int>* near) const;
  bool IsGoal(const Vec2& position) const;

  // The controls that keep the limits after pose's last command.
  std::vector<int> ControlsAfter(const LatticePose& pose) const;
  // The command that slows the robot down the most within the limits (no
  // lattice control needed): played when no primitive is free.
  MoveCommand BrakeCommand(const LatticePose& pose) const;
  static LatticePose PoseOf(const RobotState& robot);
  int control_count() const { return static_cast<int>(controls_.size()); }
  const LatticeControl& control(int c) const { return controls_[c]; }
  MoveCommand CommandOf(int c) const;
  MoveCommand CommandFor(const LatticeControl& control) const;
  // Static cost-to-go (8-connected cell moves, static cells only) of the
  // position's cell, units; infinity where the goal cannot be reached.
  float CostToGo(const Vec2& position) const;

 private:
  struct Node {
    LatticePose pose;
    int parent;
    int control;
    int depth;
    double f;
    double h;
  };
  bool Keeps(const LatticePose& pose, const LatticeControl& next) const;
  // A state's merge key: position bins, heading bin, last control, depth,
  // each whole (no field can spill into another's bits).
  struct Key {
    std::int64_t x, y;
    std::int32_t heading, control, depth;
    bool operator==(const Key& o) const {
      return x == o.x && y == o.y && heading == o.heading && control == o.control && depth == o.depth;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Key KeyOf(const LatticePose& pose, int control, int depth, double heading0) const;
  double Heuristic(const LatticePose& pose, bool exact);
  int RampTicks(const LatticePose& pose, double distance) const;
  void BuildCostToGo();

  KinematicsDef kinematics_;
  ArenaDef arena_;
  double radius_;
  Vec2 goal_centre_;
  Cell goal_;
  double goal_tolerance_;
  GeodesicBound geodesic_;  // O's bound around the static cells
  double heading_bin_ = 0.0;  // unicycle: radians
  double position_bin_ = 0.25;  // units: options_.position_bin, or narrower for slow moves
  LatticeOptions options_;
  std::vector<LatticeControl> controls_;
  std::vector<std::vector<int>> successors_;  // per control: the controls allowed after it
  std::vector<float> cost_to_go_;
  std::function<bool(int, int)> is_static_;
};

}  // namespace dynav
