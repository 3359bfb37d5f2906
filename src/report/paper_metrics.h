// Every metric the paper publishes for Tables I-IV, tested against our runs:
// the paper's 80 per-run rows (worlds/paper/paper_runs.csv) against the
// records of `dynav paper` (docs/STATISTICS.md, "Paper vs dynav: every
// published metric").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynav/run_record.h"

namespace dynav {

// One row of the paper's Tables I-IV.
struct PaperRun {
  std::string table;    // "I".."IV"
  int run = 0;          // Simulation_No, 1-based as printed
  std::string planner;  // "A" or "B"
  int iterations = 0;
  double distance = 0.0;
  bool crashed = false;
};

// Reads paper_runs.csv (header table,run,planner,iterations,distance,crashed);
// a malformed row or a repeated (table, planner, run) is an InputError at
// FILE:LINE:COL.
std::vector<PaperRun> ParsePaperRuns(const std::string& text, const std::string& file_name);

// One published metric of one table: the paper's value from its 20 rows,
// ours over all our runs, and the two-sided p-value of the paper's value
// under ours (exact binomial for crash rates, a bootstrap of 20-run samples
// of our paired runs for the rest).
struct PaperMetric {
  std::string table;
  std::string planner;  // the planner measured, "A/B" for a ratio or a share
  std::string metric;   // e.g. "mean distance, reached runs"
  std::string key;      // e.g. "distance_reached", for summary.json
  bool paper_defined = false;  // false: the paper's rows leave it undefined (no crashed run)
  double paper = 0.0;
  int paper_n = 0;       // the paper's runs behind the value (reached ones for a reached-only mean)
  bool ours_defined = false;
  double ours = 0.0;
  std::int64_t ours_n = 0;
  bool tested = false;   // both defined and a p-value computed
  double p = 1.0;
};

// Bootstrap replicates and the fixed seed of their generator.
constexpr int kPaperBootstrapReplicates = 20000;
constexpr std::uint64_t kPaperBootstrapSeed = 20240531;
// The family-wise threshold the issue fixes: 5 % over about 25 tests.
constexpr double kPaperConsistentP = 0.002;

// The metrics of one table. paper: every row of the paper (other tables are
// skipped); ours: our records of the world. Each planner of ours that has
// the paper's name gets the crash rate and the means of iterations and
// distance over all, reached and crashed runs; every such planner other than
// "A" also the share of runs in which its row equals A's; Table III also
// A's mean iterations and distance over B's (the paper's 50 % and 52.5 %).
std::vector<PaperMetric> ComparePaperMetrics(const std::string& table, const std::vector<PaperRun>& paper,
                                             const std::vector<RunRecord>& ours);

// Two-sided exact binomial p-value of k successes in n under rate p: the
// total probability of the outcomes no more likely than k.
double BinomialTwoSidedP(int k, int n, double p);

}  // namespace dynav
