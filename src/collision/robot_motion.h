// A continuous robot's tick (robot.model holonomic or unicycle): whether a
// command keeps the model's limits, and the path it makes the robot's centre
// follow (a straight segment or, for a turning unicycle, an arc).
#pragma once

#include <string>

#include "collision/swept_arc.h"
#include "dynav/robot_state.h"

namespace dynav {

// What is wrong with command for the robot in state robot (its kinematics
// and last command), e.g. "speed 1.2 above max_speed 1"; "" when it keeps
// every limit. Limits hold to 1e-9 (a planner's clamp may round).
std::string ContinuousCommandProblem(const RobotState& robot, const MoveCommand& command);

// The command nearest `wanted` that keeps every limit of the robot's model:
// a holonomic velocity capped at max_speed, then moved from the last one
// towards it by at most max_accel (both sets are disks, so the result keeps
// both); a unicycle twist moved from the last one by at most max_accel and
// max_alpha, then clamped to max_speed and max_omega. A command within the
// limits comes back as it is. The grid robot's move is clamped to
// max_speed on each axis.
MoveCommand ReachableCommand(const RobotState& robot, const MoveCommand& wanted);

// The path of the robot's centre over the tick (t in [0, 1]) under command,
// which must keep the limits.
Arc ContinuousPath(const RobotState& robot, const MoveCommand& command);

// The robot after following path for the whole tick: pose, last command,
// cell.
void FinishContinuousMove(const Arc& path, const MoveCommand& command, RobotState* robot);

}  // namespace dynav
