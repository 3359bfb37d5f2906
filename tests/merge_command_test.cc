// The library half of `dynav merge`: MergeRecords, and that shards written
// and read back through runs.csv/timings.csv merge into exactly the files of
// an unsharded run. (A CLI test needs the world loader; it comes later.)
#include <gtest/gtest.h>

#include <cmath>

#include "dynav/input_error.h"
#include "report/report_files.h"
#include "report_test_data.h"

namespace dynav {
namespace {

using testing::TableOneRecords;
using testing::TableOneWorld;

// Records whose floats have more digits than runs.csv keeps.
std::vector<RunRecord> LongDigitRecords() {
  std::vector<RunRecord> records = TableOneRecords();
  for (RunRecord& r : records) {
    r.distance += std::sqrt(2.0) * 1e-7 * (r.run + 1);
    r.min_clearance = r.min_clearance / 3.0 + 1e-3 * std::sqrt(3.0);
    r.plan_us_mean = std::acos(-1.0) * (r.run + 1);
  }
  return records;
}

// What `dynav run --shard K/N` leaves on disk, read back as merge reads it.
std::vector<RunRecord> ShardThroughFiles(const std::vector<RunRecord>& all, int k, int n) {
  std::vector<RunRecord> shard;
  for (const RunRecord& r : all) {
    if (r.run % n == k - 1) shard.push_back(r);
  }
  const std::vector<NamedFile> files = FormatWorldReport(TableOneWorld(), shard);
  std::vector<RunRecord> read = ParseRunsCsv(files[0].content, "runs.csv");
  ParseTimingsCsv(files[1].content, "timings.csv", &read);
  return read;
}

TEST(MergeRecordsTest, ThreeShardsGiveTheUnshardedFiles) {
  const std::vector<RunRecord> all = LongDigitRecords();
  const std::vector<NamedFile> unsharded = FormatWorldReport(TableOneWorld(), all);
  const std::vector<RunRecord> merged = MergeRecords(
      {ShardThroughFiles(all, 2, 3), ShardThroughFiles(all, 3, 3), ShardThroughFiles(all, 1, 3)});
  const std::vector<NamedFile> files = FormatWorldReport(TableOneWorld(), merged);
  ASSERT_EQ(files.size(), unsharded.size());
  for (size_t i = 0; i < files.size(); ++i) {
    EXPECT_EQ(files[i].name, unsharded[i].name);
    EXPECT_EQ(files[i].content, unsharded[i].content) << files[i].name;
  }
  EXPECT_EQ(files[0].name, "runs.csv");
  EXPECT_EQ(files[1].name, "timings.csv");
  EXPECT_EQ(files[2].name, "summary.md");
  EXPECT_EQ(files[3].name, "summary.json");
}

TEST(MergeRecordsTest, SortsLikeRunsCsv) {
  const std::vector<RunRecord> merged = MergeRecords(
      {ShardThroughFiles(TableOneRecords(), 2, 2), ShardThroughFiles(TableOneRecords(), 1, 2), {}});
  ASSERT_EQ(merged.size(), 40u);
  for (size_t i = 0; i < merged.size(); ++i) {
    EXPECT_EQ(merged[i].planner, i < 20 ? "A" : "B");
    EXPECT_EQ(merged[i].run, static_cast<int>(i % 20));
  }
}

TEST(MergeRecordsTest, DuplicateRunAcrossShardsNamesBoth) {
  const std::vector<RunRecord> all = TableOneRecords();
  try {
    MergeRecords({ShardThroughFiles(all, 1, 2), ShardThroughFiles(all, 1, 3)},
                 {"s1/table1/runs.csv", "s2/table1/runs.csv"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), "s2/table1/runs.csv");
    EXPECT_NE(what.find("planner A, run 0 is also in s1/table1/runs.csv"), std::string::npos)
        << what;
  }
}

TEST(MergeRecordsTest, SameRunOfOtherPlannersOrWorldsIsNoDuplicate) {
  std::vector<RunRecord> a = {testing::MakeRecord("A", 0, {5, 1.0, 0})};
  std::vector<RunRecord> b = {testing::MakeRecord("B", 0, {5, 1.0, 0})};
  std::vector<RunRecord> other_world = a;
  other_world[0].world = "table2";
  EXPECT_EQ(MergeRecords({a, b, other_world}).size(), 3u);
  EXPECT_THROW(MergeRecords({a, b, a}), InputError);
}

}  // namespace
}  // namespace dynav
