#include "vector_sim.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include "dynav/spl.h"

namespace dynav_python {

using dynav::Outcome;

namespace {

// From the robot's centre to the goal cell's (cells apart, for the grid robot).
double GoalDistance(const dynav::Simulation& sim) {
  const dynav::Vec2 d = dynav::RobotCentre(sim.robot()) - dynav::CellCentre(sim.goal());
  return std::hypot(d.x(), d.y());
}

EnvStatus StatusOf(const dynav::Simulation& sim) {
  if (!sim.done()) return EnvStatus::kRunning;
  switch (sim.record().outcome) {
    case Outcome::kReached: return EnvStatus::kReached;
    case Outcome::kCrashed: return EnvStatus::kCrashed;
    case Outcome::kTimeout: return EnvStatus::kTimeout;
    case Outcome::kInvalid: return EnvStatus::kInvalid;
  }
  return EnvStatus::kTimeout;  // unreachable; keeps -Wreturn-type quiet
}

// Whether an episode that ended with status is terminated (not truncated).
bool Terminated(EnvStatus status) {
  return status == EnvStatus::kReached || status == EnvStatus::kCrashed || status == EnvStatus::kInvalid;
}

}  // namespace

VectorSim::VectorSim(std::shared_ptr<const dynav::WorldDef> world, dynav::PlannerDef planner,
                     int num_envs, int threads, RewardDef reward, bool frames)
    : world_(std::move(world)),
      model_(dynav::Model::Compile(*world_, /*space_time=*/false)),
      planner_(std::move(planner)),
      reward_(reward),
      max_obstacles_(world_->obstacles.AgentCount()),
      frames_(frames),
      envs_(num_envs),
      pool_(std::min(threads, num_envs)) {}

void VectorSim::Start(int i, int run) {
  Slot& env = envs_[i];
  // Every env shares the world's one compiled model; a reset reuses the state.
  if (env.sim)
    env.sim->Reset(run);
  else
    env.sim = std::make_unique<dynav::Simulation>(model_, planner_, run);
  env.run = run;
  env.ended = false;
  if (frames_) env.frame.Start(*world_, planner_, run);
}

void VectorSim::Observe(int i, const ObservationBuffers& obs) const {
  const dynav::Simulation& sim = *envs_[i].sim;
  std::int64_t* robot = obs.robot + 2 * i;
  robot[0] = sim.robot().cell.x;
  robot[1] = sim.robot().cell.y;
  std::int64_t* goal = obs.goal + 2 * i;
  goal[0] = sim.goal().x;
  goal[1] = sim.goal().y;

  double* row = obs.obstacles + static_cast<std::size_t>(i) * max_obstacles_ * kObstacleColumns;
  // A lidar may estimate more disks than the world holds (one split in
  // two): the first max_obstacles_ in beam order are kept.
  const auto& all = sim.sensed();
  const size_t kept = std::min(all.size(), static_cast<size_t>(max_obstacles_));
  assert(scan_beams() > 0 || kept == all.size());
  const std::vector<dynav::SensedObstacle> sensed(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kept));
  for (const dynav::SensedObstacle& o : sensed) {
    *row++ = o.position.x();
    *row++ = o.position.y();
    *row++ = o.velocity.x();
    *row++ = o.velocity.y();
    *row++ = o.radius;
    *row++ = o.id;
  }
  for (int k = static_cast<int>(sensed.size()); k < max_obstacles_; ++k) {
    std::fill(row, row + kObstacleColumns - 1, 0.0);
    row[kObstacleColumns - 1] = -1.0;
    row += kObstacleColumns;
  }

  if (obs.pose != nullptr) {
    const dynav::RobotState& r = sim.robot();
    double* pose = obs.pose + 3 * static_cast<std::size_t>(i);
    pose[0] = r.position.x();
    pose[1] = r.position.y();
    const bool unicycle = r.kinematics.model == dynav::RobotModel::kUnicycle;
    pose[2] = unicycle ? r.heading : 0.0;  // as Simulation.pose
    double* command = obs.command + 2 * static_cast<std::size_t>(i);
    command[0] = unicycle ? r.speed : r.velocity.x();
    command[1] = unicycle ? r.omega : r.velocity.y();
  }

  // The scan reads the range on every beam until the first reading
  // arrives (latency): nothing seen yet.
  if (obs.scan != nullptr) {
    double* scan = obs.scan + static_cast<std::size_t>(i) * scan_beams();
    const std::vector<double>& ranges = sim.scan();
    if (ranges.empty())
      std::fill(scan, scan + scan_beams(), scan_range());
    else
      std::copy(ranges.begin(), ranges.end(), scan);
  }

  // [y, x] is the grid's own row-major index y * width + x.
  const dynav::PlanningGrid& g = sim.grid();
  const int n = g.size();
  std::uint8_t* cell = obs.grid + static_cast<std::size_t>(i) * n;
  const dynav::CellState* state = g.data();
  for (int k = 0; k < n; ++k) cell[k] = state[k] != dynav::CellState::kFree;
}

void VectorSim::Reset(const std::vector<int>& runs, const ObservationBuffers& obs, std::int64_t* run_out) {
  assert(static_cast<int>(runs.size()) == num_envs());
  started_ = false;
  pool_.ParallelFor(num_envs(), [&](int i) {
    Start(i, runs[i]);
    Observe(i, obs);
  });
  started_ = true;
  for (int i = 0; i < num_envs(); ++i) run_out[i] = runs[i];
  next_run_ = runs.empty() ? next_run_ : *std::max_element(runs.begin(), runs.end()) + 1;
}

double VectorSim::Shortest() {
  std::call_once(shortest_once_, [this] { shortest_ = dynav::FreeShortestDistance(*world_); });
  return shortest_;
}

EnvStatus VectorSim::Play(int i, dynav::MoveCommand command, double* reward) {
  Slot& env = envs_[i];
  if (continuous()) command = env.sim->ReachableCommand(command);
  const double before = GoalDistance(*env.sim);
  if (frames_) {  // Step is Advance then Sense; the frame needs Advance's bodies
    const dynav::Cell from = env.sim->robot().cell;
    env.samples.clear();
    env.sim->Advance(command, &env.samples);
    env.sim->Sense();
    env.frame.Update(from, command, env.samples, *env.sim);
  } else {
    env.sim->Step(command);
  }
  const EnvStatus status = StatusOf(*env.sim);
  // A crash and an invalid command both earn `crashed`: failures.
  *reward = status == EnvStatus::kReached ? reward_.reached
            : Terminated(status)          ? reward_.crashed
                                          : reward_.tick;
  if (reward_.progress != 0.0) *reward += reward_.progress * (before - GoalDistance(*env.sim));
  if (status != EnvStatus::kRunning) {
    env.ended = true;
    env.last_record = env.sim->record();
    env.last_record.spl = dynav::Spl(Shortest(), env.last_record);
  }
  return status;
}

void VectorSim::Step(const dynav::MoveCommand* commands, const StepBuffers& out) {
  assert(started_);
  // Autoreset runs are handed out here, in env order, so that they do not
  // depend on which thread finishes first.
  for (Slot& env : envs_)
    if (env.ended) env.pending_run = next_run_++;
  pool_.ParallelFor(num_envs(), [&](int i) {
    Slot& env = envs_[i];
    EnvStatus status = EnvStatus::kRunning;
    out.reward[i] = 0.0;
    if (env.ended) {
      Start(i, env.pending_run);
    } else {
      status = Play(i, commands[i], &out.reward[i]);
    }
    out.terminated[i] = Terminated(status);
    out.truncated[i] = status == EnvStatus::kTimeout;
    out.status[i] = static_cast<std::uint8_t>(status);
    out.run[i] = env.run;
    Observe(i, out.obs);
  });
}

}  // namespace dynav_python
