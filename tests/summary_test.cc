// Goldens are the paper's Table I means and python3 statistics on its rows.
#include "report/summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "report_test_data.h"

namespace dynav {
namespace {

using testing::TableOneRecords;
using testing::TableOneWorld;

TEST(SummarizeTest, ReproducesThePaperTableOneMeans) {
  const WorldSummary s = Summarize(TableOneWorld(), TableOneRecords());
  ASSERT_EQ(s.planners.size(), 2u);
  const PlannerSummary& a = s.planners[0];
  const PlannerSummary& b = s.planners[1];
  EXPECT_EQ(a.planner, "A");
  EXPECT_EQ(b.planner, "B");
  EXPECT_EQ(a.runs, 20);
  EXPECT_EQ(a.crashed, 10);
  EXPECT_EQ(a.reached, 10);
  EXPECT_EQ(a.timeouts, 0);
  EXPECT_DOUBLE_EQ(a.failure_rate, 0.5);
  EXPECT_NEAR(a.failure_interval.lo, 0.2993, 5e-5);
  EXPECT_NEAR(a.failure_interval.hi, 0.7007, 5e-5);
  EXPECT_NEAR(a.iterations_all.mean, 81.6, 1e-12);
  EXPECT_NEAR(a.iterations_all.sd, 40.457124803530235, 1e-10);
  EXPECT_NEAR(a.distance_all.mean, 106.692505, 1e-10);  // the paper prints 106.6925
  EXPECT_NEAR(a.iterations_reached.mean, 113.2, 1e-12);
  EXPECT_NEAR(a.iterations_reached.sd, 28.330588102300705, 1e-10);
  EXPECT_NEAR(a.distance_reached.mean, 145.70398, 1e-10);
  EXPECT_NEAR(a.distance_reached.sd, 16.64738202332927, 1e-10);
  EXPECT_NEAR(b.iterations_all.mean, 131.35, 1e-12);
  EXPECT_NEAR(b.distance_all.mean, 174.6321, 1e-4);
  EXPECT_EQ(b.crashed, 1);
  ASSERT_EQ(b.mean_counters.size(), 1u);
  EXPECT_EQ(b.mean_counters[0].first, "repulsion_ticks");
  EXPECT_NEAR(b.mean_counters[0].second, 57.0 / 20.0, 1e-12);  // sum of run % 7 over 0..19
  // Every fixture run has a finite clearance (crashed runs 0).
  EXPECT_EQ(a.min_clearance.n, 20);
}

TEST(SummarizeTest, ComparesWithThePaper) {
  const WorldSummary s = Summarize(TableOneWorld(), TableOneRecords());
  EXPECT_EQ(s.reference_table, "I");
  for (const PlannerSummary& p : s.planners) {
    ASSERT_TRUE(p.has_paper) << p.planner;
    EXPECT_TRUE(p.paper.failure_rate_inside) << p.planner;
  }
  EXPECT_NEAR(s.planners[1].paper.failure_interval.lo, 0.0089, 5e-5);
  EXPECT_NEAR(s.planners[1].paper.failure_interval.hi, 0.2361, 5e-5);
  EXPECT_DOUBLE_EQ(s.planners[0].paper.iterations, 81.6);

  WorldDef off = TableOneWorld();
  off.reference.rows[1].failure_rate = 0.65;  // 13/20: [0.4329, 0.8188] excludes 0.05
  EXPECT_FALSE(Summarize(off, TableOneRecords()).planners[1].paper.failure_rate_inside);
}

TEST(SummarizeTest, McNemarOnPairedCrashes) {
  const WorldSummary s = Summarize(TableOneWorld(), TableOneRecords());
  ASSERT_EQ(s.pairs.size(), 1u);
  const PairSummary& pair = s.pairs[0];
  EXPECT_EQ(pair.first, "A");
  EXPECT_EQ(pair.second, "B");
  EXPECT_EQ(pair.paired_runs, 20);
  EXPECT_EQ(pair.first_only_crashed, 9);  // A crashed, B did not
  EXPECT_EQ(pair.second_only_crashed, 0);
  EXPECT_NEAR(pair.mcnemar_p, 2.0 / 512.0, 1e-15);
}

TEST(SummarizeTest, IndependentOfRecordOrder) {
  std::vector<RunRecord> shuffled = TableOneRecords();
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  const WorldSummary a = Summarize(TableOneWorld(), TableOneRecords());
  const WorldSummary b = Summarize(TableOneWorld(), shuffled);
  for (size_t i = 0; i < a.planners.size(); ++i) {
    EXPECT_EQ(a.planners[i].planner, b.planners[i].planner);
    EXPECT_EQ(a.planners[i].distance_all.mean, b.planners[i].distance_all.mean);
    EXPECT_EQ(a.planners[i].distance_all.sd, b.planners[i].distance_all.sd);
  }
}

TEST(SummarizeTest, TimeoutsAreCountedApartAndNotFailures) {
  std::vector<RunRecord> records = TableOneRecords();
  records[1].outcome = Outcome::kTimeout;  // A, run 1: was reached
  records[0].min_clearance = std::numeric_limits<double>::infinity();
  const PlannerSummary a = Summarize(TableOneWorld(), records).planners[0];
  EXPECT_EQ(a.timeouts, 1);
  EXPECT_EQ(a.reached, 9);
  EXPECT_EQ(a.crashed, 10);
  EXPECT_EQ(a.iterations_all.n, 20);
  EXPECT_EQ(a.iterations_reached.n, 9);
  EXPECT_EQ(a.min_clearance.n, 19);
}

TEST(SummarizeTest, InvalidRunsAreCountedApartAndAreFailures) {
  std::vector<RunRecord> records = TableOneRecords();
  records[1] = testing::AsInvalid(records[1], 12);  // A, run 1: was reached (B reached it too)
  const WorldSummary summary = Summarize(TableOneWorld(), records);
  const PlannerSummary& a = summary.planners[0];
  EXPECT_EQ(a.invalid, 1);
  EXPECT_EQ(a.crashed, 10);  // crashed means crash
  EXPECT_EQ(a.reached, 9);
  EXPECT_EQ(a.timeouts, 0);
  EXPECT_DOUBLE_EQ(a.failure_rate, 11.0 / 20.0);
  EXPECT_EQ(a.failure_interval.lo, WilsonInterval(11, 20).lo);
  EXPECT_EQ(a.iterations_all.n, 20);
  EXPECT_EQ(a.iterations_reached.n, 9);
  EXPECT_EQ(summary.planners[1].invalid, 0);
  // A failed alone in one more paired run than before (9).
  EXPECT_EQ(summary.pairs[0].first_only_crashed, 10);
}

TEST(SummarizeTest, PlannerOrderAndAllPairs) {
  WorldDef world = TableOneWorld();
  world.planners[0].name = "B";  // the world file lists B first
  world.planners[1].name = "A";
  std::vector<RunRecord> records = TableOneRecords();
  for (int i = 0; i < 20; ++i) {
    records.push_back(testing::MakeRecord("Z", i, testing::TableOneA()[i]));
    records.push_back(testing::MakeRecord("C", i, testing::TableOneB()[i]));
  }
  const WorldSummary s = Summarize(world, records);
  std::vector<std::string> names;
  for (const PlannerSummary& p : s.planners) names.push_back(p.planner);
  EXPECT_EQ(names, (std::vector<std::string>{"B", "A", "C", "Z"}));
  ASSERT_EQ(s.pairs.size(), 6u);
  EXPECT_EQ(s.pairs[0].first, "B");
  EXPECT_EQ(s.pairs[0].second, "A");
  EXPECT_EQ(s.pairs[0].first_only_crashed, 0);
  EXPECT_EQ(s.pairs[0].second_only_crashed, 9);
  EXPECT_EQ(s.pairs[5].first, "C");
  EXPECT_EQ(s.pairs[5].second, "Z");
  EXPECT_FALSE(s.planners[2].has_paper);
}

TEST(SummarizeTest, PairsOnlyCommonRuns) {
  std::vector<RunRecord> records = TableOneRecords();
  records.erase(records.begin() + 20);  // B, run 0
  const WorldSummary s = Summarize(TableOneWorld(), records);
  EXPECT_EQ(s.pairs[0].paired_runs, 19);
  EXPECT_EQ(s.pairs[0].first_only_crashed, 8);
}

}  // namespace
}  // namespace dynav

namespace dynav {
namespace {

RunRecord Outcome3(const std::string& planner, int run, Outcome outcome, double spl = 0.0) {
  RunRecord r;
  r.planner = planner;
  r.run = run;
  r.outcome = outcome;
  r.crashed = outcome == Outcome::kCrashed;
  r.ticks = 100 + run;
  r.spl = spl;
  return r;
}

// Regret and unavoidable crashes against the world's oracle, worked by hand:
// P crashes in runs 0, 1, 2; the oracle crashes in run 1 and times out in
// run 2, so two of P's three crashes were unavoidable and its regret is
// 3/4 - 1/4.
TEST(SummarizeTest, RegretAndUnavoidableCrashesAgainstTheOracle) {
  WorldDef world;
  PlannerDef p, o;
  p.name = "P";
  o.name = "O";
  o.type = "oracle";
  world.planners = {p, o};
  const std::vector<RunRecord> records = {
      Outcome3("P", 0, Outcome::kCrashed), Outcome3("P", 1, Outcome::kCrashed), Outcome3("P", 2, Outcome::kCrashed),
      Outcome3("P", 3, Outcome::kReached, 0.5), Outcome3("O", 0, Outcome::kReached, 1.0),
      Outcome3("O", 1, Outcome::kCrashed), Outcome3("O", 2, Outcome::kTimeout), Outcome3("O", 3, Outcome::kReached, 0.9)};
  const WorldSummary s = Summarize(world, records);
  ASSERT_EQ(s.planners.size(), 2u);
  const PlannerSummary& ps = s.planners[0];
  ASSERT_TRUE(ps.has_oracle);
  EXPECT_DOUBLE_EQ(ps.regret, 0.5);
  EXPECT_EQ(ps.unavoidable_crashes, 2);
  EXPECT_DOUBLE_EQ(ps.spl.mean, 0.125);
  EXPECT_EQ(ps.ticks_to_goal.n, 1);
  EXPECT_DOUBLE_EQ(ps.ticks_to_goal.mean, 103.0);
  EXPECT_DOUBLE_EQ(s.planners[1].regret, 0.0);
  // Without an oracle in the world there is no regret.
  world.planners[1].type = "astar";
  EXPECT_FALSE(Summarize(world, records).planners[0].has_oracle);
}

}  // namespace
}  // namespace dynav
