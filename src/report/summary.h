// Per-world statistics over the runs of every planner (SPEC section 4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynav/run_record.h"
#include "report/statistics.h"
#include "dynav/world_def.h"

namespace dynav {

// The paper's published numbers for one planner, beside ours.
struct PaperComparison {
  double iterations = 0.0;
  double distance = 0.0;
  double failure_rate = 0.0;
  int runs = 20;
  Interval failure_interval;         // Wilson 95% of the paper's failures / runs
  bool failure_rate_inside = false;  // ours lies inside failure_interval
};

struct PlannerSummary {
  std::string planner;
  std::int64_t runs = 0;
  std::int64_t reached = 0;
  std::int64_t crashed = 0;
  std::int64_t timeouts = 0;  // neither reached nor crashed; not failures
  std::int64_t invalid = 0;   // ended by a command outside the robot's limits; failures
  double failure_rate = 0.0;  // (crashed + invalid) / runs
  Interval failure_interval;  // Wilson 95%
  MeanSd iterations_all;      // over all runs, as the paper averages
  MeanSd distance_all;
  MeanSd iterations_reached;  // over reached runs only
  MeanSd distance_reached;
  // Over runs with a finite clearance (runs without obstacles have none);
  // n == 0 when no run had one.
  MeanSd min_clearance;
  // The mean per run of each counter column of the world's runs.csv
  // (report_files.h, CounterColumns), by name; 0 for a counter this
  // planner does not keep.
  std::vector<std::pair<std::string, double>> mean_counters;
  MeanSd spl;            // over all runs (0 for a run that did not reach)
  MeanSd ticks_to_goal;  // over reached runs
  // A continuous robot's (RunRecord::has_motion, set when any run has it):
  // over reached runs, as ticks_to_goal, so that a short crashed run does
  // not read as a smooth one.
  bool has_motion = false;
  MeanSd mean_abs_jerk;
  MeanSd angular_effort;
  // Against the world's oracle (the first planner of type oracle), over the
  // run indices both have: regret is this failure rate (crashed or
  // invalid) minus the oracle's, and
  // unavoidable_crashes counts this planner's crashes in runs the oracle did
  // not finish (no move sequence reaches the goal there without contact).
  bool has_oracle = false;
  double regret = 0.0;
  std::int64_t unavoidable_crashes = 0;
  bool has_paper = false;
  PaperComparison paper;
};

// Paired failures (crashed or invalid) of two planners over the run indices
// both have.
struct PairSummary {
  std::string first;
  std::string second;
  std::int64_t paired_runs = 0;
  std::int64_t first_only_crashed = 0;   // discordant: first failed, second did not
  std::int64_t second_only_crashed = 0;  // discordant: second failed, first did not
  double mcnemar_p = 1.0;                // exact two-sided
};

struct WorldSummary {
  std::string world;
  std::string reference_table;  // the paper's table, empty when none
  std::vector<PlannerSummary> planners;
  std::vector<PairSummary> pairs;  // every pair (i < j) in planner order
};

// Planner order: world.planners first (those that have records), then any
// other planner in the records by name. Independent of the records' order.
WorldSummary Summarize(const WorldDef& world, const std::vector<RunRecord>& records);

}  // namespace dynav
