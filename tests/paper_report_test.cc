#include "report/paper_report.h"

#include <gtest/gtest.h>

namespace dynav {
namespace {

RunRecord Record(const std::string& planner, int run, Outcome outcome, double distance = 100.0) {
  RunRecord r;
  r.world = "w";
  r.planner = planner;
  r.run = run;
  r.outcome = outcome;
  r.crashed = outcome == Outcome::kCrashed;
  r.distance = distance;
  return r;
}

// A table whose A and B crash in a_crashes and b_crashes of 10 runs.
PaperTableResult Table(const std::string& name, int a_crashes, int b_crashes) {
  PaperTableResult t;
  t.world.name = "table-" + name;
  t.world.reference.table = name;
  PlannerDef a, b;
  a.name = "A";
  b.name = "B";
  t.world.planners = {a, b};
  for (int run = 0; run < 10; ++run) {
    t.records.push_back(Record("A", run, run < a_crashes ? Outcome::kCrashed : Outcome::kReached));
    t.records.push_back(Record("B", run, run < b_crashes ? Outcome::kCrashed : Outcome::kReached));
  }
  t.summary = Summarize(t.world, t.records);
  return t;
}

TEST(PaperReportTest, OrderingsFollowThePaperAndCatchViolations) {
  // The paper's pattern: I A 5 B 1, II A 6 B 6, III A 3 B 0, IV A 9 B 5 (of 10).
  std::vector<PaperTableResult> tables = {Table("I", 5, 1), Table("II", 6, 6), Table("III", 3, 0),
                                          Table("IV", 9, 5)};
  auto checks = CheckPaperOrderings(tables);
  ASSERT_EQ(checks.size(), 8u);
  for (const OrderingCheck& c : checks) EXPECT_TRUE(c.holds) << c.statement << ": " << c.detail;

  tables[2] = Table("III", 6, 0);  // a faster robot no longer helps A
  checks = CheckPaperOrderings(tables);
  int failing = 0;
  for (const OrderingCheck& c : checks) failing += !c.holds;
  EXPECT_EQ(failing, 1);
  tables[1] = Table("II", 4, 6);  // B worse than A in Table II
  checks = CheckPaperOrderings(tables);
  EXPECT_FALSE(checks[1].holds);
}

TEST(PaperReportTest, FigureRunMatchesEachFiguresStory) {
  std::vector<RunRecord> records = {
      Record("A", 0, Outcome::kReached, 137), Record("B", 0, Outcome::kReached, 137),
      Record("A", 1, Outcome::kCrashed),      Record("B", 1, Outcome::kCrashed),
      Record("A", 2, Outcome::kCrashed),      Record("B", 2, Outcome::kReached),
      Record("A", 3, Outcome::kReached, 137), Record("B", 3, Outcome::kReached, 150)};
  EXPECT_EQ(ChooseFigureRun("I", records), 2);    // Fig. 4: A fails, B reaches
  EXPECT_EQ(ChooseFigureRun("II", records), 1);   // Fig. 5: both fail
  EXPECT_EQ(ChooseFigureRun("III", records), 3);  // Fig. 6: both reach, B longer
  EXPECT_EQ(ChooseFigureRun("IV", records), 1);   // Fig. 7: both fail
  EXPECT_EQ(ChooseFigureRun("I", {records[0], records[1]}), 0);  // none such: run 0
  EXPECT_EQ(ChooseFigureRun("I", {}), -1);
  // Planners are found by name: a third planner's records change nothing,
  // though it sorts before B and crashes where B reaches.
  records.push_back(Record("AA", 1, Outcome::kReached, 137));
  records.push_back(Record("AA", 2, Outcome::kCrashed));
  EXPECT_EQ(ChooseFigureRun("I", records), 2);
  EXPECT_EQ(ChooseFigureRun("II", records), 1);
}

TEST(PaperReportTest, IndexAndSummaryJsonCarryEveryMetricWithItsPValue) {
  std::vector<PaperTableResult> tables = {Table("I", 5, 1)};
  PaperMetric m;
  m.table = "I";
  m.planner = "B";
  m.metric = "mean distance";
  m.key = "distance_all";
  m.paper_defined = m.ours_defined = m.tested = true;
  m.paper = 174.6321;
  m.ours = 144.56;
  m.paper_n = 20;
  m.ours_n = 500;
  m.p = 0.0004;
  tables[0].metrics.push_back(m);
  m.key = "crash_rate";
  m.metric = "crash rate";
  m.paper = 0.05;
  m.ours = 0.1;
  m.p = 0.7;
  tables[0].metrics.push_back(m);
  const std::string index = FormatPaperIndex(tables);
  EXPECT_NE(index.find("| I | B | mean distance | 174.63 (20) | 144.56 (500) | 0.0004 | **no** |"), std::string::npos)
      << index;
  EXPECT_NE(index.find("| I | B | crash rate | 0.050 (20) | 0.100 (500) | 0.7 | yes |"), std::string::npos);
  EXPECT_NE(index.find("1 of 2 metrics are consistent"), std::string::npos);
  const std::string json = FormatPaperSummaryJson(tables);
  EXPECT_NE(json.find("\"metrics_consistent\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"key\": \"distance_all\""), std::string::npos);
  EXPECT_EQ(CountConsistentMetrics(tables), std::make_pair(2, 1));
}

TEST(PaperReportTest, TablePageListsTheFirstTwentyRunsWithTheirMean) {
  PaperTableResult t = Table("I", 0, 0);
  for (int run = 10; run < 30; ++run) {
    t.records.push_back(Record("A", run, Outcome::kCrashed, 10.0));
    t.records.push_back(Record("B", run, Outcome::kReached, 10.0));
  }
  t.summary = Summarize(t.world, t.records);
  const std::string page = FormatPaperTablePage(t);
  EXPECT_NE(page.find("| 20 |"), std::string::npos);
  EXPECT_EQ(page.find("| 21 |"), std::string::npos);
  // Runs 0-9 reached (100.0), 10-19 crashed (10.0): A's mean distance 55.
  EXPECT_NE(page.find("| MEAN/AVERAGE | 0 | 55.0000 | 0.5 |"), std::string::npos) << page;
}

}  // namespace
}  // namespace dynav
