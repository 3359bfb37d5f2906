// A quick guard on the calibration of the paper worlds (docs/CALIBRATION.md):
// 100 paired runs of Tables I and IV must give failure rates in generous bands
// around the calibrated ones, and the paper's orderings between them.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "cli_runner.h"

namespace dynav::testing {
namespace {

// Crash fraction per planner, from runs.csv (column 1 planner, column 5 crashed).
std::map<std::string, double> FailureRates(const std::string& csv) {
  std::map<std::string, std::pair<int, int>> counts;  // crashed, runs
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string field, planner;
    for (int column = 0; std::getline(fields, field, ','); ++column) {
      if (column == 1) planner = field;
      if (column == 5) {
        counts[planner].first += field == "1";
        ++counts[planner].second;
      }
    }
  }
  std::map<std::string, double> rates;
  for (const auto& [planner, c] : counts) rates[planner] = double(c.first) / c.second;
  return rates;
}

TEST(CalibrationTest, TablesIAndIVLieInBandsAroundTheCalibratedRates) {
  const auto out = FreshTempDir("calibration");
  const auto r = RunDynav("run worlds/paper/table1-sparse.yaml worlds/paper/table4-dense.yaml --runs 100 --jobs 2 "
                          "--quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  auto sparse = FailureRates(ReadFile(out / "table1-sparse" / "runs.csv"));
  auto dense = FailureRates(ReadFile(out / "table4-dense" / "runs.csv"));
  ASSERT_EQ(sparse.size(), 2u);
  ASSERT_EQ(dense.size(), 2u);

  // About three standard errors of 100 runs around the 500-run rates.
  EXPECT_GE(sparse["A"], 0.35);
  EXPECT_LE(sparse["A"], 0.70);
  EXPECT_GE(sparse["B"], 0.07);
  EXPECT_LE(sparse["B"], 0.31);
  EXPECT_GE(dense["A"], 0.62);
  EXPECT_LE(dense["A"], 0.95);
  EXPECT_GE(dense["B"], 0.30);
  EXPECT_LE(dense["B"], 0.60);

  // The paper's orderings: B fails less than A; ten obstacles raise both.
  EXPECT_LT(sparse["B"], sparse["A"]);
  EXPECT_LT(dense["B"], dense["A"]);
  EXPECT_GT(dense["A"], sparse["A"]);
  EXPECT_GT(dense["B"], sparse["B"]);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace dynav::testing
