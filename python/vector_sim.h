// N runs of one world stepped together: the C++ core of dynav.Env (N = 1)
// and dynav.VectorEnv. It knows nothing of Python; the binding hands it raw
// output buffers and releases the GIL around Reset and Step.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "dynav/frame.h"
#include "dynav/run_record.h"
#include "dynav/simulation.h"
#include "dynav/world_def.h"
#include "env_frame.h"
#include "worker_pool.h"

namespace dynav_python {

// The reward of one played tick (docs/EMBEDDING.md, "Reward").
struct RewardDef {
  double reached = 1.0;   // the tick that reaches the goal
  double crashed = -1.0;  // the tick that crashes, or that is invalid
  double tick = -0.001;   // any other tick, the one that times out included
  // Added on every tick: progress * (distance to goal before - after), cells.
  double progress = 0.0;
};

// What one env's episode is doing after a step. kInvalid (a command outside
// the robot's limits) cannot come from step(), which refuses such actions
// first, but is the record's outcome should the simulator end a run so.
enum class EnvStatus : std::uint8_t { kRunning = 0, kReached, kCrashed, kTimeout, kInvalid };

// One observation per env, each a slice of these buffers (row-major):
// robot and goal (2) int64, obstacles (K, 6) float64, grid (H, W) uint8,
// with a lidar scan (B) float64, and for a continuous robot pose (3) and
// command (2) float64.
struct ObservationBuffers {
  std::int64_t* robot = nullptr;
  std::int64_t* goal = nullptr;
  double* obstacles = nullptr;
  std::uint8_t* grid = nullptr;
  double* scan = nullptr;     // null unless scan_beams() > 0
  double* pose = nullptr;     // x, y, heading; null unless continuous()
  double* command = nullptr;  // the last command (the model's pair); null unless continuous()
};

struct StepBuffers {
  ObservationBuffers obs;
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  std::int64_t* run = nullptr;        // the run index each env plays
  std::uint8_t* status = nullptr;     // EnvStatus
};

class VectorSim {
 public:
  // Obstacle rows of an observation: x, y, vx, vy, radius, id (-1: no
  // obstacle, the row is padding).
  static constexpr int kObstacleColumns = 6;

  // world must outlive the VectorSim (the binding keeps it alive). With
  // frames, each env keeps the FrameSnapshot of its state for render().
  VectorSim(std::shared_ptr<const dynav::WorldDef> world, dynav::PlannerDef planner, int num_envs,
            int threads, RewardDef reward, bool frames = false);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_.threads(); }
  int max_obstacles() const { return max_obstacles_; }
  // A lidar's beams (the observation's `scan`), 0 for other sensors; its
  // range, the largest value a beam reads (the planner's sensing_radius).
  int scan_beams() const {
    return world_->robot.sensor.type == dynav::SensorType::kLidar ? world_->robot.sensor.beams : 0;
  }
  double scan_range() const { return planner_.sensing.sensing_radius; }
  int width() const { return world_->arena.width; }
  int height() const { return world_->arena.height; }
  int max_speed() const { return world_->robot.max_speed; }
  // Whether the robot moves continuously (robot.model holonomic or
  // unicycle): its actions are then the model's command, (vx, vy) or
  // (speed, omega), as floats, and its observation carries pose and command.
  bool continuous() const { return world_->robot.kinematics.continuous(); }
  const dynav::KinematicsDef& kinematics() const { return world_->robot.kinematics; }
  const dynav::WorldDef& world() const { return *world_; }
  const dynav::PlannerDef& planner() const { return planner_; }
  const RewardDef& reward() const { return reward_; }

  // Starts env i on run runs[i] and writes its observation and run. Throws
  // InputError when a run's random placement finds no room.
  void Reset(const std::vector<int>& runs, const ObservationBuffers& obs, std::int64_t* run_out);
  // Plays one tick in every env: commands holds one per env, already checked
  // against the action space: a grid robot's within max_speed; a continuous
  // robot's any request, of which the env plays the reachable command
  // (Simulation::ReachableCommand). An env whose episode ended on the previous
  // step is reset instead (Gymnasium's next-step autoreset): its action is
  // ignored, it starts run next_run() and reports reward 0, not ended.
  void Step(const dynav::MoveCommand* commands, const StepBuffers& out);
  // Whether Reset succeeded; Step needs it.
  bool started() const { return started_; }
  // Whether env i is waiting for that autoreset.
  bool ended(int i) const { return envs_[i].ended; }
  // The record of env i's last finished episode (SPL set as RunBatch sets it).
  const dynav::RunRecord& last_record(int i) const { return envs_[i].last_record; }
  const dynav::Simulation& simulation(int i) const { return *envs_[i].sim; }
  // Env i's current state as a frame; null without frames or before Reset.
  const dynav::FrameSnapshot* frame(int i) const {
    return frames_ && envs_[i].sim ? &envs_[i].frame.snapshot() : nullptr;
  }
  // The run the next autoreset starts; Reset(runs) sets it past max(runs).
  int next_run() const { return next_run_; }

 private:
  struct Slot {
    std::unique_ptr<dynav::Simulation> sim;
    int run = 0;
    bool ended = false;
    int pending_run = 0;  // the run an autoreset starts
    dynav::RunRecord last_record;
    EnvFrame frame;                          // with frames only
    std::vector<dynav::BodySample> samples;  // Advance's, with frames only
  };
  void Start(int i, int run);
  void Observe(int i, const ObservationBuffers& obs) const;
  // Plays env i's tick; returns its status and sets *reward.
  EnvStatus Play(int i, dynav::MoveCommand command, double* reward);

  std::shared_ptr<const dynav::WorldDef> world_;
  std::shared_ptr<const dynav::Model> model_;  // world_ compiled, for every env
  dynav::PlannerDef planner_;
  RewardDef reward_;
  int max_obstacles_ = 0;
  // FreeShortestDistance for SPL, computed when the first episode ends: it
  // costs more than many ticks, and an Env that is made and dropped needs none.
  double Shortest();
  std::once_flag shortest_once_;
  double shortest_ = 0.0;
  int next_run_ = 0;
  bool started_ = false;
  bool frames_ = false;
  std::vector<Slot> envs_;
  WorkerPool pool_;
};

}  // namespace dynav_python
