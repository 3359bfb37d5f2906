// A quick guard on the calibration of the paper worlds (docs/CALIBRATION.md):
// 100 paired runs of Tables I and IV must give failure rates inside the 95%
// Wilson intervals of the paper's 20-run rates, mean iterations and distance
// inside the paper's own 95% intervals for its means (mean +- 2 standard
// errors of its 20 rows, worlds/paper/paper_runs.csv), and the paper's
// orderings between them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.h"
#include "report/paper_metrics.h"
#include "report/report_files.h"
#include "report/statistics.h"

namespace dynav::testing {
namespace {

struct Means {
  double crash_rate = 0, iterations = 0, distance = 0;
};

std::map<std::string, Means> OurMeans(const std::vector<RunRecord>& records) {
  std::map<std::string, std::vector<const RunRecord*>> by;
  for (const RunRecord& r : records) by[r.planner].push_back(&r);
  std::map<std::string, Means> out;
  for (const auto& [planner, runs] : by) {
    Means m;
    for (const RunRecord* r : runs) m.crash_rate += r->crashed, m.iterations += r->iterations, m.distance += r->distance;
    m.crash_rate /= runs.size(), m.iterations /= runs.size(), m.distance /= runs.size();
    out[planner] = m;
  }
  return out;
}

// [mean - 2 se, mean + 2 se] of the paper's 20 values.
Interval PaperMeanInterval(const std::vector<double>& values) {
  const MeanSd d = DescribeSample(values);
  const double se = d.sd / std::sqrt(static_cast<double>(d.n));
  return {d.mean - 2 * se, d.mean + 2 * se};
}

void ExpectLikeThePaper(const std::string& table, const std::vector<PaperRun>& paper,
                        const std::map<std::string, Means>& ours) {
  for (const std::string planner : {"A", "B"}) {
    std::vector<double> iterations, distance;
    int crashed = 0;
    for (const PaperRun& r : paper) {
      if (r.table != table || r.planner != planner) continue;
      iterations.push_back(r.iterations);
      distance.push_back(r.distance);
      crashed += r.crashed;
    }
    ASSERT_EQ(iterations.size(), 20u);
    const Means& m = ours.at(planner);
    const Interval rate = WilsonInterval(crashed, 20);
    const Interval it = PaperMeanInterval(iterations), dist = PaperMeanInterval(distance);
    EXPECT_TRUE(rate.Contains(m.crash_rate)) << table << " " << planner << " crash rate " << m.crash_rate;
    EXPECT_TRUE(it.Contains(m.iterations)) << table << " " << planner << " iterations " << m.iterations << " not in ["
                                           << it.lo << ", " << it.hi << "]";
    EXPECT_TRUE(dist.Contains(m.distance)) << table << " " << planner << " distance " << m.distance << " not in ["
                                           << dist.lo << ", " << dist.hi << "]";
  }
}

TEST(CalibrationTest, TablesIAndIVLieInsideThePapersIntervals) {
  const auto out = FreshTempDir("calibration");
  const auto r = RunDynav("run worlds/paper/table1-sparse.yaml worlds/paper/table4-dense.yaml --runs 100 --planners A,B --jobs 2 "
                          "--quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto sparse = OurMeans(ParseRunsCsv(ReadFile(out / "table1-sparse" / "runs.csv"), "runs.csv"));
  const auto dense = OurMeans(ParseRunsCsv(ReadFile(out / "table4-dense" / "runs.csv"), "runs.csv"));
  ASSERT_EQ(sparse.size(), 2u);
  ASSERT_EQ(dense.size(), 2u);
  const std::vector<PaperRun> paper =
      ParsePaperRuns(ReadFile("worlds/paper/paper_runs.csv"), "worlds/paper/paper_runs.csv");
  ExpectLikeThePaper("I", paper, sparse);
  ExpectLikeThePaper("IV", paper, dense);

  // The paper's orderings: B fails less than A; ten obstacles raise both.
  EXPECT_LT(sparse.at("B").crash_rate, sparse.at("A").crash_rate);
  EXPECT_LT(dense.at("B").crash_rate, dense.at("A").crash_rate);
  EXPECT_GT(dense.at("A").crash_rate, sparse.at("A").crash_rate);
  EXPECT_GT(dense.at("B").crash_rate, sparse.at("B").crash_rate);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace dynav::testing
