// What one run of one planner produced (SPEC section 4).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace dynav {

// kInvalid: the planner commanded a move outside the robot's limits
// (|vx| or |vy| > max_speed); the simulator ends the run there, in every
// build (docs/MODEL.md, "Invalid commands").
enum class Outcome { kReached, kCrashed, kTimeout, kInvalid };

// "reached", "crashed", "timeout", "invalid".
const char* OutcomeName(Outcome outcome);
// Inverse of OutcomeName; returns false for an unknown name.
bool ParseOutcome(const std::string& name, Outcome* outcome);
// Whether a run with this outcome counts as a failure: crashed or invalid.
bool IsFailure(Outcome outcome);

// runs.csv's columns (SPEC section 5): these, then one per counter (by
// name), then kRunsCsvTailColumns. A counter may take none of their names.
inline constexpr const char* kRunsCsvHeadColumns[] = {
    "world", "planner", "run", "seed", "outcome", "crashed", "iterations", "moves", "ticks", "distance",
    "min_clearance", "crash_time"};
inline constexpr const char* kRunsCsvTailColumns[] = {"hit", "spl", "ticks_to_goal"};
// A continuous robot's motion columns (RunRecord::has_motion), after the
// counters and before the tail; worlds with the grid robot have none, so
// their runs.csv is the paper's.
inline constexpr const char* kRunsCsvMotionColumns[] = {"mean_abs_jerk", "angular_effort"};
// Whether name is one of kRunsCsvMotionColumns (inline: the world loader's
// column checks sit below sim, which holds the rest of this header's code).
inline bool IsMotionColumn(const std::string& name) {
  for (const char* column : kRunsCsvMotionColumns)
    if (name == column) return true;
  return false;
}

struct RunRecord;
// The value of record's counter `name`; 0 when the record has none of it.
long long CounterValue(const RunRecord& record, const std::string& name);
// The value of record's motion column `name` (kRunsCsvMotionColumns).
double MotionValue(const RunRecord& record, const std::string& name);

struct RunRecord {
  std::string world;    // WorldDef::name
  std::string planner;  // PlannerDef::name
  int run = 0;          // run index, 0-based
  std::uint64_t seed = 0;  // the run's own seed, derived from (world seed, run)
  Outcome outcome = Outcome::kTimeout;
  int crashed = 0;      // 1 when outcome is kCrashed
  int iterations = 0;   // the paper's count: moves + 2 when reached, moves + 1 otherwise
  int moves = 0;        // ticks whose motion completed, waits included
  int ticks = 0;        // ticks simulated, a crashing or invalid one included
  double distance = 0.0;  // sum of completed move lengths
  // Smallest robot-to-obstacle surface distance over continuous time;
  // infinity when the run had no obstacles.
  double min_clearance = std::numeric_limits<double>::infinity();
  // Time of the first contact in ticks (tick index + fraction); -1 when none.
  double crash_time = -1.0;
  // The planner's counters (PlannerRegistration::counters), summed over the
  // run's ticks, by name; runs.csv has a column for each counter of any
  // planner of the world, and a planner without it reads 0 there.
  std::vector<std::pair<std::string, long long>> counters;
  // A continuous robot's motion over its completed moves (docs/STATISTICS.md,
  // "Motion of continuous robots"); has_motion is set for every run of a
  // world whose robot is holonomic or unicycle, and only then does runs.csv
  // carry the two columns.
  bool has_motion = false;
  // Mean over the completed moves of |p[k+1] - 3 p[k] + 3 p[k-1] - p[k-2]|,
  // the third difference of the centre sampled at tick ends, the robot
  // standing before tick 0; units per tick^3; 0 without a completed move.
  double mean_abs_jerk = 0.0;
  // Radians turned: a unicycle's sum of |omega| over its completed ticks; a
  // holonomic robot's sum of the turns of its velocity's direction between
  // successive moving ticks.
  double angular_effort = 0.0;
  // Success weighted by path length (dynav/spl.h): the obstacle-free
  // shortest distance over max(it, distance) when reached, else 0. Set by
  // RunBatch, which knows the world's shortest distance.
  double spl = 0.0;
  // What the robot crashed into: an obstacle id (>= 0), kHitStatic for a
  // static cell or the border, kHitNone when it did not crash.
  int hit = kHitNone;
  static constexpr int kHitNone = -1;
  static constexpr int kHitStatic = -2;
  // Why the run ended invalid: planner, run, tick and command, e.g.
  // "planner 'A' at run 3, tick 7 commanded (5, 0), outside the robot's
  // max_speed 1; the run ends invalid"; empty for every other outcome. Not
  // in runs.csv (the outcome is): dynav run, sweep and paper print it as a
  // warning (FormatInvalidRunsWarning).
  std::string message;
  // Wall-clock planning cost. Not deterministic, so kept out of runs.csv.
  double plan_us_mean = 0.0;
  double plan_us_max = 0.0;
};

}  // namespace dynav
