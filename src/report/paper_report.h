// The reproduction of the paper's Tables I-IV: the comparison page of all
// four tables, the paper's orderings between them, and which run to draw
// for each of Figs. 4-7.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/paper_metrics.h"
#include "dynav/run_record.h"
#include "report/summary.h"
#include "dynav/world_def.h"

namespace dynav {

// One paper world after its batch.
struct PaperTableResult {
  WorldDef world;
  WorldSummary summary;
  std::vector<RunRecord> records;
  int figure_run = -1;           // the run drawn, -1 when none
  std::string figure_path;       // A beside B, relative to the output folder
  std::vector<std::string> gif_paths;  // one per planner, relative
  // Every metric the paper publishes for this table with its p-value; empty
  // without the paper's rows (ComparePaperMetrics).
  std::vector<PaperMetric> metrics;
};

// One of the paper's qualitative findings, checked on our rates.
struct OrderingCheck {
  std::string statement;  // e.g. "B fails no more than A in Table I"
  bool holds = false;
  std::string detail;     // the rates compared
};

// B <= A in every table; faster obstacles raise B's failures (II > I); a
// faster robot lowers A's (III < I); ten obstacles raise both (IV > I).
// Tables are found by their reference table name; missing ones are skipped.
std::vector<OrderingCheck> CheckPaperOrderings(const std::vector<PaperTableResult>& tables);

// The oracle's bound over every table: the runs in which some planner
// reached the goal, and those of them in which the world's oracle did not
// (which would mean the oracle is not exact; expected none).
struct OracleBoundCheck {
  bool has_oracle = false;
  int runs_checked = 0;        // (table, run) pairs in which another planner reached
  std::vector<std::string> violations;  // "Table IV run 12: C reached, O crashed"
};
OracleBoundCheck CheckOracleBound(const std::vector<PaperTableResult>& tables);

// (metrics tested, metrics consistent with the paper: p >= kPaperConsistentP)
// over every table's metrics.
std::pair<int, int> CountConsistentMetrics(const std::vector<PaperTableResult>& tables);

// The run to draw for a table, in the spirit of its figure: Table I (Fig. 4)
// A crashed and B reached; II (Fig. 5) both crashed; III (Fig. 6) both
// reached with B's path longer; IV (Fig. 7) both crashed. The first such run,
// else run 0. Planners are found by name (A and B); other planners are
// ignored, and without both it is run 0.
int ChooseFigureRun(const std::string& table, const std::vector<RunRecord>& records);

// index.md: every table's rates with Wilson intervals beside the paper's,
// whether each lies in the paper's interval, means, McNemar p-values, the
// orderings, every published metric with its p-value, and the figures.
std::string FormatPaperIndex(const std::vector<PaperTableResult>& tables);

// summary.json of the whole reproduction: per table and planner the failure
// rate against the paper's, every published metric with its p-value, how
// many metrics are consistent (p >= kPaperConsistentP), and the orderings.
std::string FormatPaperSummaryJson(const std::vector<PaperTableResult>& tables);

// table.md of one world: the paper-style table of its first 20 runs (as the
// paper printed them) with their MEAN/AVERAGE row.
std::string FormatPaperTablePage(const PaperTableResult& table);

}  // namespace dynav
