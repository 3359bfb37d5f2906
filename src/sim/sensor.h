// The robot's obstacle sensor (docs/MODEL.md, "Sensing"): which obstacles it
// sees (a disk, or a cone occluded by static cells and nearer obstacles),
// and what the planner gets of them (noise, dropout, latency).
#pragma once

#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "dynav/robot_state.h"
#include "dynav/sensed_obstacle.h"
#include "dynav/world_def.h"
#include "physics/physics_world.h"
#include "sim/disk_tracker.h"
#include "sim/lidar_scan.h"
#include "sim/sensor_pose.h"

namespace dynav {

// The sensor a planner of the world uses: robot.sensor with the planner's
// range (its sensing_radius; docs/WORLD_FORMAT.md, "Sensing").
SensorDef EffectiveSensor(const WorldDef& world, const PlannerDef& planner);

// Whether the disk sensor sees obstacle o: its disk comes closer than range
// to the centre (centre distance minus radius below range).
bool InDiskRange(const SensorPose& pose, const ObstacleState& o);

// Whether a cone sensor sees obstacles[target]: some ray of the closed cone
// passes through the target's open disk, enters it closer than range, and
// the segment from the centre to that entry point touches no blocked cell
// of arena and no other obstacle's disk (closed shapes, so the rays that
// pass form an open set: seen means seen through a fan of rays). Exact: the
// directions where this changes are finitely many (docs/MODEL.md), and one
// ray at each and between each two is tested.
bool ConeSees(const SensorPose& pose, const ArenaDef& arena, const std::vector<ObstacleState>& obstacles,
              size_t target);

// The obstacles the pose sees, as a noise-free reading (id = index).
void SeeObstacles(const SensorDef& sensor, const SensorPose& pose, const ArenaDef& arena,
                  const std::vector<ObstacleState>& obstacles, std::vector<SensedObstacle>* seen);

// Dropout and noise, drawn from (run_seed, tick, obstacle id) alone: the
// draws of one obstacle at one tick are the same whatever else the reading
// holds, for every planner.
void CorruptReading(const SensorDef& sensor, std::uint64_t run_seed, int tick, std::vector<SensedObstacle>* seen);

// One planner's sensor over a run: keeps the heading (the direction of the
// robot's last move, toward the goal before the first), a lidar's tracks,
// and the readings that wait out the latency.
class ObstacleSensor {
 public:
  ObstacleSensor(const WorldDef& world, const PlannerDef& planner);

  // Senses truth at tick for the grid robot on robot_cell; *sensed
  // receives what the planner gets this tick: the reading of tick -
  // latency, or nothing before that. Sensing one tick twice replaces its
  // reading.
  void Sense(std::uint64_t run_seed, int tick, Cell robot_cell, const std::vector<ObstacleState>& truth,
             std::vector<SensedObstacle>* sensed);
  // The same for any robot: the grid robot as above; a continuous robot
  // senses from its exact centre, a unicycle facing its heading, a
  // holonomic robot its last velocity's direction (a stop keeps it, toward
  // the goal before it first moves).
  void Sense(std::uint64_t run_seed, int tick, const RobotState& robot, const std::vector<ObstacleState>& truth,
             std::vector<SensedObstacle>* sensed);

  const SensorDef& sensor() const { return sensor_; }
  double heading() const { return heading_; }
  // This tick's pose and, for a lidar, its scan as cast now (before the
  // latency; what frames draw).
  const SensorPose& pose() const { return pose_; }
  const LidarScan& scan() const { return scan_; }
  // A lidar's ranges as the planner gets them this tick (latency applied;
  // empty before the first reading arrives, and for other sensors).
  const std::vector<double>& delayed_ranges() const { return delayed_ranges_; }

 private:
  struct Reading {
    int tick = 0;
    std::vector<SensedObstacle> obstacles;
    std::vector<double> ranges;
  };
  // Senses from centre facing heading_ (set by the caller).
  void SenseFrom(std::uint64_t run_seed, int tick, const Vec2& centre, const std::vector<ObstacleState>& truth,
                 std::vector<SensedObstacle>* sensed);
  // The reading of this tick, before latency.
  void Read(std::uint64_t run_seed, int tick, const std::vector<ObstacleState>& truth, Reading* reading);

  const WorldDef& world_;
  SensorDef sensor_;
  bool started_ = false;
  Cell last_cell_;
  double heading_ = 0.0;
  SensorPose pose_;
  LidarScan scan_;
  std::vector<DiskEstimate> disks_;
  DiskTracker tracker_;
  std::vector<double> delayed_ranges_;
  std::deque<Reading> readings_;  // by tick, oldest first
};

}  // namespace dynav
