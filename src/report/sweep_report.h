// The tidy tables of `dynav sweep` (docs/SWEEPS.md): sweep.csv, one row per
// cell and planner, sweep_runs.csv, the per-run rows of every cell, and the
// body of its report.html.
#pragma once

#include <string>
#include <vector>

#include "dynav/run_record.h"
#include "report/summary.h"
#include "dynav/world_def.h"

namespace dynav {

// One cell of a sweep after its runs.
struct SweepCellResult {
  std::vector<std::string> values;  // one per varied key, as given
  WorldSummary summary;
  std::vector<RunRecord> records;
  // The paper world this cell equals in every key but name, seed, runs and
  // reference (the sweep passes through it); empty when none.
  std::string paper_world;
  ReferenceDef paper;  // its reference rows (the paper's published numbers)
};

// sweep.csv: header KEY...,planner,runs,reached,crashed,timeouts,invalid,
// crash_rate (the failure rate: crashed and invalid),crash_lo,crash_hi,iterations_mean,distance_mean,iterations_reached_mean,
// distance_reached_mean,spl_mean,paper_world,paper_table,paper_runs,paper_crash_rate,
// paper_crash_lo,paper_crash_hi; one row per cell (in grid order) and
// planner (in the world's order). The interval is Wilson's 95 %; the paper
// columns are empty where the cell is no paper world or the paper has no
// row for the planner. Floats %.10g.
std::string FormatSweepCsv(const std::vector<std::string>& keys, const std::vector<SweepCellResult>& cells);

// sweep_runs.csv: KEY... then the columns of runs.csv, the rows of each
// cell's runs.csv in grid order.
std::string FormatSweepRunsCsv(const std::vector<std::string>& keys, const std::vector<SweepCellResult>& cells);

// report.html's body for a sweep of base over keys: the plots (PNG names
// under plots/) and one table row per cell and planner, with the paper's
// rate where the cell is a paper world.
std::string FormatSweepMarkdown(const WorldDef& base, const std::vector<std::string>& keys,
                                const std::vector<SweepCellResult>& cells, const std::vector<std::string>& plots);

// Whether two loaded worlds run alike but for name, seed, runs and
// reference: the test by which a sweep cell is a paper world.
bool SameWorldButRuns(const WorldDef& a, const WorldDef& b);

}  // namespace dynav
