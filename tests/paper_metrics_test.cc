// The paper's 80 rows as transcribed (worlds/paper/paper_runs.csv) against
// the MEAN/AVERAGE rows and rates the paper prints, and the tests that
// compare them with our runs.
#include "report/paper_metrics.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "dynav/input_error.h"

namespace dynav {
namespace {

std::vector<PaperRun> ShippedRows() {
  const std::string path = std::string(DYNAV_SOURCE_DIR) + "/worlds/paper/paper_runs.csv";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return ParsePaperRuns(text.str(), path);
}

struct Printed {
  double iterations, distance, crash_rate;
};

TEST(PaperMetricsTest, TranscribedRowsSumToThePapersPrintedMeans) {
  // MEAN/AVERAGE rows of Tables I-IV as printed in the paper.
  const std::map<std::pair<std::string, std::string>, Printed> printed = {
      {{"I", "A"}, {81.6, 106.6925, 0.5}},     {{"I", "B"}, {131.35, 174.6321, 0.05}},
      {{"II", "A"}, {61.65, 80.3894, 0.65}},   {{"II", "B"}, {99.55, 134.8286, 0.6}},
      {{"III", "A"}, {41.35, 110.3418, 0.35}}, {{"III", "B"}, {82.65, 210.1788, 0.0}},
      {{"IV", "A"}, {47.8, 64.0555, 0.9}},     {{"IV", "B"}, {148.3, 198.1589, 0.55}}};
  const std::vector<PaperRun> rows = ShippedRows();
  ASSERT_EQ(rows.size(), 160u);
  std::map<std::pair<std::string, std::string>, std::vector<PaperRun>> by;
  for (const PaperRun& r : rows) by[{r.table, r.planner}].push_back(r);
  ASSERT_EQ(by.size(), 8u);
  for (const auto& [key, expected] : printed) {
    const auto& runs = by[key];
    ASSERT_EQ(runs.size(), 20u) << key.first << key.second;
    double iterations = 0, distance = 0, crashed = 0;
    for (const PaperRun& r : runs) iterations += r.iterations, distance += r.distance, crashed += r.crashed;
    EXPECT_NEAR(iterations / 20, expected.iterations, 1e-9) << key.first << key.second;
    // The paper rounds each row and the mean to 4 decimals.
    EXPECT_NEAR(distance / 20, expected.distance, 1e-4) << key.first << key.second;
    EXPECT_NEAR(crashed / 20, expected.crash_rate, 1e-12) << key.first << key.second;
  }
}

// Our records made from the paper's own rows, repeated `copies` times.
std::vector<RunRecord> AsRecords(const std::vector<PaperRun>& rows, const std::string& table, int copies) {
  std::vector<RunRecord> records;
  for (int c = 0; c < copies; ++c)
    for (const PaperRun& p : rows) {
      if (p.table != table) continue;
      RunRecord r;
      r.planner = p.planner;
      r.run = c * 20 + p.run - 1;
      r.iterations = p.iterations;
      r.distance = p.distance;
      r.outcome = p.crashed ? Outcome::kCrashed : Outcome::kReached;
      r.crashed = p.crashed;
      records.push_back(r);
    }
  return records;
}

const PaperMetric& Find(const std::vector<PaperMetric>& metrics, const std::string& planner, const std::string& key) {
  for (const PaperMetric& m : metrics)
    if (m.planner == planner && m.key == key) return m;
  static PaperMetric none;
  ADD_FAILURE() << "no metric " << planner << " " << key;
  return none;
}

TEST(PaperMetricsTest, ThePapersOwnRowsAreConsistentWithThemselves) {
  const std::vector<PaperRun> rows = ShippedRows();
  // The paper's shares of runs in which B's row equals A's: 4, 2, 7, 0 of 20.
  const std::map<std::string, double> same = {{"I", 0.2}, {"II", 0.1}, {"III", 0.35}, {"IV", 0.0}};
  for (const auto& [table, share] : same) {
    const auto metrics = ComparePaperMetrics(table, rows, AsRecords(rows, table, 25));
    EXPECT_NEAR(Find(metrics, "A/B", "same_as_A").paper, share, 1e-12) << table;
    for (const PaperMetric& m : metrics) {
      EXPECT_NEAR(m.ours, m.paper, 1e-9) << table << " " << m.planner << " " << m.key;
      if (m.tested) EXPECT_GT(m.p, 0.2) << table << " " << m.planner << " " << m.key;
    }
  }
  // Table III: 41.35 / 82.65 = 50 % and 110.3418 / 210.1788 = 52.5 % (sec. VII.C).
  const auto three = ComparePaperMetrics("III", rows, AsRecords(rows, "III", 25));
  EXPECT_NEAR(Find(three, "A/B", "ratio_iterations").paper, 41.35 / 82.65, 1e-12);
  EXPECT_NEAR(Find(three, "A/B", "ratio_distance").paper, 0.525, 5e-4);
  // No B run crashed in Table III: its crashed-only means are undefined.
  EXPECT_FALSE(Find(three, "B", "distance_crashed").paper_defined);
  EXPECT_FALSE(Find(three, "B", "distance_crashed").tested);
  // The runs behind each value: Table III A reached in 13 of 20 runs.
  EXPECT_EQ(Find(three, "A", "distance_reached").paper_n, 13);
  EXPECT_EQ(Find(three, "A", "distance_reached").ours_n, 13 * 25);
  EXPECT_EQ(Find(three, "A", "distance_all").paper_n, 20);
}

TEST(PaperMetricsTest, ARunSetFarFromThePaperGetsSmallPValues) {
  const std::vector<PaperRun> rows = ShippedRows();
  std::vector<RunRecord> ours = AsRecords(rows, "I", 25);
  // Every B path 30 % shorter: the paper's mean distance lies far out.
  for (RunRecord& r : ours)
    if (r.planner == "B") r.distance *= 0.7;
  const auto metrics = ComparePaperMetrics("I", rows, ours);
  EXPECT_LT(Find(metrics, "B", "distance_all").p, 0.002);
  EXPECT_GT(Find(metrics, "A", "distance_all").p, 0.2);
  EXPECT_GT(Find(metrics, "B", "crash_rate").p, 0.2);
}

TEST(PaperMetricsTest, ExactBinomialPValues) {
  // Golden values from the binomial pmf summed outside the code under test.
  EXPECT_NEAR(BinomialTwoSidedP(1, 20, 0.192), 0.1531794695, 1e-9);
  EXPECT_NEAR(BinomialTwoSidedP(0, 20, 0.07), 0.3952417564, 1e-9);
  EXPECT_NEAR(BinomialTwoSidedP(11, 20, 0.456), 0.5019961613, 1e-9);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(0, 20, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(BinomialTwoSidedP(3, 20, 0.0), 0.0);
}

TEST(PaperMetricsTest, MalformedRowsNameTheirLineAndColumn) {
  const std::string header = "table,run,planner,iterations,distance,crashed\n";
  try {
    ParsePaperRuns(header + "I,1,A,75,98.0,1\nV,2,A,75,98.0,0\n", "p.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 1);
  }
  EXPECT_THROW(ParsePaperRuns(header + "I,1,A,75,98.0,1\nI,1,A,75,98.0,1\n", "p.csv"), InputError);
  EXPECT_THROW(ParsePaperRuns(header + "I,1,A,75,98.0,2\n", "p.csv"), InputError);
  EXPECT_THROW(ParsePaperRuns("run,table\n", "p.csv"), InputError);
}

}  // namespace
}  // namespace dynav
