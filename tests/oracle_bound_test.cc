// The oracle bound (docs/MODEL.md, "Planners C and O"): in dense and fast
// worlds O reaches the goal in every run in which any other planner does,
// and every run O fails is confirmed unavoidable by a search written here
// apart from O's: a plain breadth-first search over (cell, tick) with the
// simulator's own swept tests, against the run's obstacles.
//
// The suite plays a few runs of each cell of the grid (counts 20 to 60,
// speeds 2 to 4); scripts/oracle_bound.sh plays thousands
// (DYNAV_ORACLE_BOUND_RUNS runs per cell, on every core) and writes the
// table of docs/ORACLE_BOUND.md (DYNAV_ORACLE_BOUND_REPORT names the file).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "collision/swept_box.h"
#include "collision/swept_circle.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "physics/physics_world.h"
#include "world/world_limits.h"

namespace dynav {
namespace {

// The earliest tick at which some sequence of moves reaches the goal
// without contact, or -1 when none does within max_ticks.
class ReachabilitySearch {
 public:
  ReachabilitySearch(const WorldDef& world, int run)
      : world_(world), physics_(world, PlaceObstacles(world, run)), substeps_(world.physics.substeps) {
    const int v = world.robot.max_speed;
    for (int vx = -v; vx <= v; ++vx)
      for (int vy = -v; vy <= v; ++vy) moves_.push_back(MoveCommand{vx, vy});
    const ArenaDef& arena = world.arena;
    const auto is_static = [&arena](int x, int y) { return arena.IsBlocked(Cell{x, y}); };
    static_free_.resize(static_cast<size_t>(arena.width) * arena.height * moves_.size());
    for (int x = 0; x < arena.width; ++x) {
      for (int y = 0; y < arena.height; ++y) {
        for (size_t m = 0; m < moves_.size(); ++m) {
          const Vec2 p = CellCentre(Cell{x, y}), d(moves_[m].vx, moves_[m].vy);
          const Cell to{x + moves_[m].vx, y + moves_[m].vy};
          static_free_[Index(Cell{x, y}) * moves_.size() + m] =
              arena.Contains(to) &&
              !SweepDiskStatic(p, p + d, world.robot.radius, arena.width, arena.height, is_static).hit;
        }
      }
    }
  }

  int EarliestArrival() {
    const ArenaDef& arena = world_.arena;
    std::vector<Cell> now{world_.robot.start}, next;
    if (AtGoal(world_.robot.start)) return 0;
    std::vector<char> seen(static_cast<size_t>(arena.width) * arena.height);
    StepObstacles();  // boundary 0
    for (int tick = 0; tick < world_.max_ticks && !now.empty(); ++tick) {
      StepObstacles();  // boundaries of this tick
      BinObstacles();
      std::fill(seen.begin(), seen.end(), 0);
      next.clear();
      for (const Cell& from : now) {
        for (size_t m = 0; m < moves_.size(); ++m) {
          const Cell to{from.x + moves_[m].vx, from.y + moves_[m].vy};
          if (!static_free_[Index(from) * moves_.size() + m] || seen[Index(to)]) continue;
          if (HitsObstacle(from, moves_[m])) continue;
          if (AtGoal(to)) return tick + 1;
          seen[Index(to)] = 1;
          next.push_back(to);
        }
      }
      std::swap(now, next);
    }
    return -1;
  }

 private:
  size_t Index(Cell c) const { return static_cast<size_t>(c.y) * world_.arena.width + c.x; }
  bool AtGoal(Cell c) const {
    return c == world_.robot.goal ||
           (CellCentre(c) - CellCentre(world_.robot.goal)).norm() < world_.robot.EffectiveGoalTolerance();
  }

  // Keeps the boundaries of one tick: positions_[k][i], k = 0..substeps.
  void StepObstacles() {
    if (positions_.empty()) {
      physics_.GetObstacles(&states_);
      positions_.assign(1, {});
      for (const ObstacleState& o : states_) positions_[0].push_back(o.position), radii_.push_back(o.radius);
      return;
    }
    std::vector<Vec2> start = positions_.back();
    positions_.assign(1, start);
    for (int s = 0; s < substeps_; ++s) {
      physics_.Step(1.0 / substeps_);
      physics_.GetObstacles(&states_);
      positions_.emplace_back();
      for (const ObstacleState& o : states_) positions_.back().push_back(o.position);
    }
  }

  // near_[cell]: the obstacles whose tick can reach a robot starting there.
  void BinObstacles() {
    const ArenaDef& arena = world_.arena;
    near_.assign(static_cast<size_t>(arena.width) * arena.height, {});
    for (size_t i = 0; i < radii_.size(); ++i) {
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const auto& at : positions_) {
        x0 = std::min(x0, at[i].x()), x1 = std::max(x1, at[i].x());
        y0 = std::min(y0, at[i].y()), y1 = std::max(y1, at[i].y());
      }
      // Contact plus the robot's longest move (a diagonal) plus a cell.
      const double reach = radii_[i] + world_.robot.radius + std::sqrt(2.0) * world_.robot.max_speed + 1.0;
      const int cx0 = std::max(0, static_cast<int>(std::floor(x0 - reach)));
      const int cx1 = std::min(arena.width - 1, static_cast<int>(std::ceil(x1 + reach)));
      const int cy0 = std::max(0, static_cast<int>(std::floor(y0 - reach)));
      const int cy1 = std::min(arena.height - 1, static_cast<int>(std::ceil(y1 + reach)));
      for (int y = cy0; y <= cy1; ++y)
        for (int x = cx0; x <= cx1; ++x) near_[Index(Cell{x, y})].push_back(static_cast<int>(i));
    }
  }

  // Simulation::Advance's obstacle test, substep by substep.
  bool HitsObstacle(Cell from, MoveCommand move) const {
    const Vec2 p = CellCentre(from), v(move.vx, move.vy);
    for (int i : near_[Index(from)]) {
      const double contact = radii_[i] + world_.robot.radius;
      for (int s = 0; s < substeps_; ++s) {
        const Vec2 robot_from = p + v * (double(s) / substeps_);
        const Vec2 robot_to = p + v * (double(s + 1) / substeps_);
        if (SweepCircles(robot_from, robot_to, positions_[s][i], positions_[s + 1][i], contact).hit) return true;
      }
    }
    return false;
  }

  const WorldDef& world_;
  PhysicsWorld physics_;
  int substeps_;
  std::vector<MoveCommand> moves_;
  std::vector<char> static_free_;
  std::vector<ObstacleState> states_;
  std::vector<double> radii_;
  std::vector<std::vector<Vec2>> positions_;
  std::vector<std::vector<int>> near_;
};

// One cell of the grid: the paper's Table I world with `count` obstacles of
// `radius` at `speed`, and the fewest substeps the loader accepts.
struct GridCell {
  int count;
  double speed;
  double radius;
};

WorldDef DenseWorld(const GridCell& c) {
  ObstaclesDef probe;
  probe.count = c.count;
  probe.max_speed = c.speed;
  probe.radius = c.radius;
  const int substeps = std::max(4, static_cast<int>(std::ceil(kSpeedHeadroom * ObstacleSpeedBound(probe) / kMaxUnitsPerStep)));
  auto set = [](const std::string& key, const std::string& value) { return WorldOverride{key, value, "oracle_bound_test"}; };
  return LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml",
                   {set("obstacles.count", std::to_string(c.count)), set("obstacles.radius", std::to_string(c.radius)),
                    set("obstacles.max_speed", std::to_string(c.speed)),
                    set("physics.substeps", std::to_string(substeps))});
}

struct CellResult {
  int runs = 0, o_reached = 0, o_failed = 0, confirmed = 0, lost_to_others = 0, contradicted = 0;
  int slower_than_search = 0;  // O reached later than the earliest arrival
};

// Plays run `run`: O first; only when O fails do the others play and the
// independent search confirm. When O reaches, its arrival is compared with
// the search's on every `check_every`-th run.
void PlayRun(const WorldDef& world, int run, bool check_arrival, CellResult* r, std::string* failure) {
  const PlannerDef* oracle = nullptr;
  for (const PlannerDef& p : world.planners)
    if (p.type == "oracle") oracle = &p;
  if (oracle == nullptr) {
    *failure = "the world has no oracle";
    return;
  }
  const RunRecord o = SimulateRun(world, *oracle, run);
  ++r->runs;
  if (o.outcome == Outcome::kReached) {
    ++r->o_reached;
    if (check_arrival) {
      const int earliest = ReachabilitySearch(world, run).EarliestArrival();
      if (earliest != o.ticks) {
        ++r->slower_than_search;
        *failure += "run " + std::to_string(run) + ": O reached at tick " + std::to_string(o.ticks) +
                    ", the search at " + std::to_string(earliest) + "\n";
      }
    }
    return;
  }
  ++r->o_failed;
  bool other_reached = false;
  for (const PlannerDef& p : world.planners) {
    if (&p == oracle) continue;
    const RunRecord other = SimulateRun(world, p, run);
    if (other.outcome == Outcome::kReached) {
      other_reached = true;
      *failure += "run " + std::to_string(run) + ": " + p.name + " reached in " + std::to_string(other.ticks) +
                  " ticks where O " + (o.outcome == Outcome::kCrashed ? "crashed" : "timed out") + "\n";
    }
  }
  if (other_reached) ++r->lost_to_others;
  const int earliest = ReachabilitySearch(world, run).EarliestArrival();
  if (earliest >= 0) {
    ++r->contradicted;
    *failure += "run " + std::to_string(run) + ": the search reaches the goal at tick " + std::to_string(earliest) +
                " where O failed\n";
  } else {
    ++r->confirmed;
  }
}

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : fallback;
}

TEST(OracleBoundTest, OracleLosesNoRunAndEveryFailureIsUnavoidable) {
  // The paper's radius (5.5) as far as placement allows it (40 obstacles
  // cover 60 % of the arena), then radius 3.
  std::vector<GridCell> cells;
  for (int count : {20, 30, 40, 50, 60})
    for (double speed : {2.0, 3.0, 4.0}) cells.push_back(GridCell{count, speed, count <= 40 ? 5.5 : 3.0});
  const int runs_per_cell = EnvInt("DYNAV_ORACLE_BOUND_RUNS", 1);
#if defined(__SANITIZE_ADDRESS__)
  // About five times slower: the densest and fastest cells only.
  cells.erase(std::remove_if(cells.begin(), cells.end(),
                             [](const GridCell& c) { return c.speed < 4.0 || c.count < 50; }),
              cells.end());
#endif
  // Arrivals checked too, on one run in check_every (the search costs far
  // more than O).
  const int check_every = EnvInt("DYNAV_ORACLE_BOUND_ARRIVAL_EVERY", 1);
  const int workers = std::getenv("DYNAV_ORACLE_BOUND_RUNS") != nullptr
                          ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                          : 1;
  std::vector<WorldDef> worlds;
  for (const GridCell& c : cells) worlds.push_back(DenseWorld(c));
  std::vector<CellResult> results(cells.size());
  std::vector<std::string> failures(cells.size());
  std::mutex mutex;
  std::atomic<int> next{0};
  const int jobs = static_cast<int>(cells.size()) * runs_per_cell;
  auto work = [&] {
    for (int job; (job = next++) < jobs;) {
      const int cell = job % static_cast<int>(cells.size()), run = job / static_cast<int>(cells.size());
      CellResult r;
      std::string failure;
      PlayRun(worlds[cell], run, run % check_every == 0, &r, &failure);
      std::lock_guard<std::mutex> lock(mutex);
      CellResult& total = results[cell];
      total.runs += r.runs, total.o_reached += r.o_reached, total.o_failed += r.o_failed;
      total.confirmed += r.confirmed, total.lost_to_others += r.lost_to_others;
      total.contradicted += r.contradicted, total.slower_than_search += r.slower_than_search;
      failures[cell] += failure;
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  for (std::thread& t : pool) t.join();

  std::string table =
      "| obstacles | radius | speed | substeps | runs | O reached | O failed | confirmed unavoidable | lost to another "
      "planner | contradicted by the search | arrival later than the search's |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  CellResult all;
  for (size_t i = 0; i < cells.size(); ++i) {
    const CellResult& r = results[i];
    char row[256];
    std::snprintf(row, sizeof row, "| %d | %g | %g | %d | %d | %d | %d | %d | %d | %d | %d |\n", cells[i].count,
                  cells[i].radius, cells[i].speed, worlds[i].physics.substeps, r.runs, r.o_reached, r.o_failed, r.confirmed,
                  r.lost_to_others, r.contradicted, r.slower_than_search);
    table += row;
    all.runs += r.runs, all.o_reached += r.o_reached, all.o_failed += r.o_failed, all.confirmed += r.confirmed;
    all.lost_to_others += r.lost_to_others, all.contradicted += r.contradicted;
    all.slower_than_search += r.slower_than_search;
    EXPECT_EQ(failures[i], "") << cells[i].count << " obstacles at speed " << cells[i].speed;
  }
  char total[256];
  std::snprintf(total, sizeof total, "| all | | | | %d | %d | %d | %d | %d | %d | %d |\n", all.runs, all.o_reached,
                all.o_failed, all.confirmed, all.lost_to_others, all.contradicted, all.slower_than_search);
  table += total;
  std::printf("%s", table.c_str());
  if (const char* report = std::getenv("DYNAV_ORACLE_BOUND_REPORT")) std::ofstream(report) << table;
  EXPECT_EQ(all.confirmed, all.o_failed);
  EXPECT_EQ(all.runs, jobs);
}

}  // namespace
}  // namespace dynav
