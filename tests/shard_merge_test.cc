// `dynav merge` joins whole experiments only (issue 26): a shard left out, a
// shard given twice or of another count, or an interrupted shard is exit 2
// with one line, unless --partial, which says partial in the manifest.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "cli_runner.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using testing::ReadFile;
using testing::RunDynav;

const std::string kWorld = "run worlds/paper/table1-sparse.yaml --runs 4 --quiet";

// dir/sK_N: shard K/N of the 4-run batch.
std::string Shard(const fs::path& dir, int k, int n, const std::string& env = "") {
  const fs::path out = dir / ("s" + std::to_string(k) + "_" + std::to_string(n));
  RunDynav(kWorld + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " --out '" + out.string() + "'", env);
  return " '" + out.string() + "'";
}

// The merge is refused with exit 2, one line naming the first shard's
// world folder and the reason, and nothing written.
void ExpectRefused(const fs::path& dir, const std::string& shards, const std::string& reason,
                   const std::string& out = "merged") {
  const auto r = RunDynav("merge --out '" + (dir / out).string() + "'" + shards);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("merge --partial"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / out));
}

TEST(ShardMerge, OneShardOfTwoIsRefused) {
  const auto dir = FreshTempDir("merge-one-of-two");
  ExpectRefused(dir, Shard(dir, 1, 2), "shard 2/2 is not among the folders given");
}

TEST(ShardMerge, ThreeShardsOfFourAreRefusedThoughEveryIndexSeemsCovered) {
  const auto dir = FreshTempDir("merge-three-of-four");
  ExpectRefused(dir, Shard(dir, 1, 4) + Shard(dir, 2, 4) + Shard(dir, 3, 4), "shard 4/4 is not among");
}

TEST(ShardMerge, MixedShardCountsAreRefused) {
  const auto dir = FreshTempDir("merge-mixed");
  ExpectRefused(dir, Shard(dir, 1, 2) + Shard(dir, 2, 4), "mixed shard counts");
}

TEST(ShardMerge, TheSameShardTwiceIsRefused) {
  const auto dir = FreshTempDir("merge-twice");
  const std::string s1 = Shard(dir, 1, 2);
  const auto copy = dir / "copy";
  fs::copy(dir / "s1_2", copy, fs::copy_options::recursive);
  ExpectRefused(dir, s1 + " '" + copy.string() + "'", "");  // duplicate rows, or both shard 1/2
}

TEST(ShardMerge, AnInterruptedShardIsRefused) {
  const auto dir = FreshTempDir("merge-interrupted");
  // A run failing the energy guard is saved like an interruption, with RESUME.txt.
  const std::string s2 = Shard(dir, 2, 2, "DYNAV_TEST_FAIL_ENERGY_RUN=3");
  ASSERT_TRUE(fs::exists(dir / "s2_2" / "table1-sparse" / "RESUME.txt"));
  ExpectRefused(dir, Shard(dir, 1, 2) + s2, "was interrupted (RESUME.txt)");
}

TEST(ShardMerge, PartialMergesAndTheManifestSaysSoWithTheMissingRuns) {
  const auto dir = FreshTempDir("merge-partial");
  const auto r = RunDynav("merge --partial --out '" + (dir / "merged").string() + "'" + Shard(dir, 1, 2));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto manifest = nlohmann::json::parse(ReadFile(dir / "merged" / "table1-sparse" / "manifest.json"));
  EXPECT_EQ(manifest.at("partial"), true);
  EXPECT_EQ(manifest.at("missing_runs"), nlohmann::json::array({1, 3}));
  // A partial merge is no shard of a later whole merge.
  ExpectRefused(dir, " '" + (dir / "merged").string() + "'", "is itself a partial merge", "again");
}

TEST(ShardMerge, EveryShardMergesWithoutAWarning) {
  const auto dir = FreshTempDir("merge-whole");
  const auto r = RunDynav("merge --out '" + (dir / "merged").string() + "'" + Shard(dir, 1, 2) + Shard(dir, 2, 2));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir / "merged" / "table1-sparse" / "manifest.json")).count("partial"), 0u);
}

// A changed timings.csv was read back unchecked; it is hashed like runs.csv.
TEST(ShardMerge, AChangedTimingsCsvIsRefused) {
  const auto dir = FreshTempDir("merge-timings");
  const std::string shards = Shard(dir, 1, 2) + Shard(dir, 2, 2);
  std::ofstream(dir / "s1_2" / "table1-sparse" / "timings.csv", std::ios::app) << "\n";
  const auto r = RunDynav("merge --out '" + (dir / "merged").string() + "'" + shards);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, (dir / "s1_2" / "table1-sparse" / "timings.csv").string() + ": error: differs from the SHA-256 in " +
                       (dir / "s1_2" / "table1-sparse" / "manifest.json").string() +
                       ": it was changed after dynav wrote it\n");
}

}  // namespace
}  // namespace dynav
