// Continuous robots (robot.model holonomic or unicycle) following what a
// grid planner decided: the tracking controllers of A and B, and the limits
// every continuous command is clamped to (docs/MODEL.md, "Continuous
// robots").
#pragma once

#include <vector>

#include "dynav/geometry.h"
#include "dynav/planning_grid.h"
#include "dynav/robot_state.h"

namespace dynav {

// The lookahead distance of the trackers: the point of the path this far
// along it from the robot, units (at least 2, at least 2 max_speed).
double TrackingLookahead(const RobotState& robot);

// The point of the polyline robot centre -> centres of path[1..] at
// distance `lookahead` along it; its end when it is shorter.
Vec2 LookaheadPoint(const RobotState& robot, const std::vector<Cell>& path, double lookahead);

// The command that follows path (robot cell first): a proportional
// velocity towards the lookahead point for a holonomic robot (gain 1 per
// tick, capped at max_speed), pure pursuit for a unicycle. Standing still
// (braking within the limits) when path has fewer than two cells. The
// speed towards each side of the arena is capped so that the robot can
// still stop before its disk reaches that side (BorderSpeedCap).
MoveCommand TrackPath(const PlanningGrid& grid, const RobotState& robot, const std::vector<Cell>& path);

// The fastest speed, units per tick, from which braking by max_accel per
// tick stops the robot within gap: v + (v - a) + ... (while positive)
// <= gap, which holds for v <= sqrt(2 a gap) - a / 2.
double StoppingSpeed(double gap, double max_accel);

// desired with each component towards a side of the grid's arena capped
// at StoppingSpeed of the robot disk's gap to that side.
Vec2 BorderSpeedCap(const PlanningGrid& grid, const RobotState& robot, const Vec2& desired);

// Whether a unicycle playing command this tick and then braking (speed and
// turn rate towards 0 by max_accel and max_alpha a tick, LimitedTwist's
// twist (0, 0)) keeps its disk off every side of the arena, each tick's arc
// swept exactly as the simulator sweeps it (touching is not a hit).
bool StopsShortOfTheBorder(const PlanningGrid& grid, RobotState robot, MoveCommand command);

// The command nearest a desired velocity that keeps the robot's limits: a
// holonomic robot's velocity moved at most max_accel towards it, a
// unicycle's twist turning towards it and driving at its speed times the
// cosine of the heading error (never backwards).
MoveCommand CommandToward(const RobotState& robot, const Vec2& velocity);

// A twist (speed, omega) clamped to the unicycle's limits: within max_accel
// and max_alpha of the last one and within max_speed and max_omega.
MoveCommand LimitedTwist(const RobotState& robot, double speed, double omega);

}  // namespace dynav
