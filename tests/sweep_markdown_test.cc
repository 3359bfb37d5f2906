// report.html's body for a sweep: one table row per cell and planner, the
// paper's rate beside the cells that are paper worlds, a link per plot.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "report/sweep_report.h"

namespace dynav {
namespace {

PlannerSummary SummaryOf(const std::string& name, int crashed, Interval interval, double iterations,
                       double distance) {
  PlannerSummary p;
  p.planner = name;
  p.runs = 20;
  p.crashed = crashed;
  p.failure_rate = crashed / 20.0;
  p.failure_interval = interval;
  p.iterations_all.mean = iterations;
  p.distance_all.mean = distance;
  return p;
}

// Two cells of obstacles.count x robot.max_speed; the second is Table I
// (5 obstacles, speed 1) with the paper's 10 of 20 and 1 of 20 crashes.
std::vector<SweepCellResult> TwoCells() {
  SweepCellResult first;
  first.values = {"1", "1"};
  first.summary.planners = {SummaryOf("A", 3, {0.0524, 0.3604}, 99.5, 137.25),
                            SummaryOf("B", 0, {0.0, 0.1611}, 102.0, 140.004)};
  SweepCellResult table_one;
  table_one.values = {"5", "1"};
  table_one.summary.planners = {SummaryOf("A", 10, {0.2993, 0.7007}, 74.01, 100.0056),
                                SummaryOf("B", 1, {0.0089, 0.2361}, 131.48, 167.6992)};
  table_one.paper_world = "table1-sparse";
  table_one.paper.table = "I";
  table_one.paper.rows = {{"A", 82.6, 110.8, 0.5, 20}, {"B", 136.35, 179.0, 0.05, 20}};
  return {first, table_one};
}

TEST(SweepMarkdown, OneRowPerCellAndPlannerWithThePapersRateWhereThereIsOne) {
  WorldDef base;
  base.name = "table1-sparse";
  base.runs = 20;
  base.seed = 7;
  const std::string md =
      FormatSweepMarkdown(base, {"obstacles.count", "robot.max_speed"}, TwoCells(), {"crash-rate.png"});
  EXPECT_EQ(md.rfind("# Sweep of table1-sparse over obstacles.count x robot.max_speed\n\n2 cells, 20 paired runs", 0),
            0u);
  EXPECT_NE(md.find("world seed 7 in every cell"), std::string::npos);
  EXPECT_NE(md.find("![crash-rate.png](plots/crash-rate.png)\n"), std::string::npos);
  EXPECT_NE(md.find("| obstacles.count | robot.max_speed | planner | runs | crash rate | 95 % interval | "
                    "iterations | distance | paper |\n|---|---|---|---|---|---|---|---|---|\n"),
            std::string::npos);
  EXPECT_NE(md.find("| 1 | 1 | A | 20 | 0.150 | [0.052, 0.360] | 99.50 | 137.25 |  |\n"), std::string::npos);
  EXPECT_NE(md.find("| 1 | 1 | B | 20 | 0.000 | [0.000, 0.161] | 102.00 | 140.00 |  |\n"), std::string::npos);
  EXPECT_NE(md.find("| 5 | 1 | A | 20 | 0.500 | [0.299, 0.701] | 74.01 | 100.01 | Table I: 0.5 |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| 5 | 1 | B | 20 | 0.050 | [0.009, 0.236] | 131.48 | 167.70 | Table I: 0.05 |\n"),
            std::string::npos);
}

TEST(SweepMarkdown, NoPlotsStillGivesTheTable) {
  WorldDef base;
  const std::string md = FormatSweepMarkdown(base, {"obstacles.count", "robot.max_speed"}, TwoCells(), {});
  EXPECT_EQ(md.find("!["), std::string::npos);
  EXPECT_NE(md.find("## Cells"), std::string::npos);
  EXPECT_NE(md.find("| 5 | 1 | B |"), std::string::npos);
}

}  // namespace
}  // namespace dynav
