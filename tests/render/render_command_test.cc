// `dynav render` and `dynav paper` figures, end to end.
#include <gtest/gtest.h>

#include "cli_runner.h"

namespace dynav {
namespace {

using testing::FreshTempDir;
using testing::ReadFile;
using testing::RunDynav;

// Width and height from a PNG's IHDR chunk (big-endian, bytes 16-23).
std::pair<int, int> PngSize(const std::string& png) {
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return {0, 0};
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST(RenderCommandTest, WritesFigureFramesAndGif) {
  const auto out = FreshTempDir("render");
  const auto r = RunDynav("render worlds/paper/table1-sparse.yaml --run 1 --planner B --size 320 --frames "
                          "--gif --every 10 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto folder = out / "table1-sparse";
  EXPECT_EQ(PngSize(ReadFile(folder / "B-run1.png")), std::make_pair(320, 320));
  EXPECT_EQ(ReadFile(folder / "B-run1.gif").substr(0, 6), "GIF89a");
  EXPECT_EQ(PngSize(ReadFile(folder / "B-run1-frames" / "00000.png")), std::make_pair(320, 320));
  EXPECT_TRUE(std::filesystem::exists(folder / "B-run1-frames" / "00010.png"));
}

TEST(RenderCommandTest, UnwritableOutputFailsAndLeavesNoFile) {
  const auto dir = FreshTempDir("render-bad");
  // A regular file where the output folder should be.
  { std::ofstream(dir / "blocker") << "x"; }
  const auto r = RunDynav("render worlds/paper/table1-sparse.yaml --run 0 --planner A --size 128 --out '" +
                          (dir / "blocker").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(dir / "blocker"), "x");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(RenderCommandTest, MissingOsmesaIsOneClearErrorAndNoFile) {
  const auto out = FreshTempDir("render-nogl");
  const auto r = RunDynav("render worlds/paper/table1-sparse.yaml --run 0 --out '" + out.string() +
                          "'", "DYNAV_OSMESA_LIBRARY=/nonexistent/libOSMesa.so");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot load the OSMesa library /nonexistent/libOSMesa.so"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "table1-sparse" / "A-run0.png"));
}

// --every chooses the ticks of --frames and --gif: alone it would do nothing.
TEST(RenderCommandTest, EveryWithoutFramesOrGifIsAnError) {
  const auto out = FreshTempDir("render-every");
  const auto r = RunDynav("render worlds/paper/table1-sparse.yaml --every 5 --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("dynav: error: --every N chooses the ticks of --frames and --gif; give one of them"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(out));
  // Given, not different from the default, is what counts.
  EXPECT_EQ(RunDynav("render worlds/paper/table1-sparse.yaml --every 1 --out '" + out.string() + "'").status, 2);
  // One world file: a second is an unexpected argument.
  const auto two = RunDynav("render worlds/paper/table1-sparse.yaml worlds/paper/table2-fast-obstacles.yaml");
  EXPECT_EQ(two.status, 2);
  EXPECT_NE(two.err.find("unexpected argument 'worlds/paper/table2-fast-obstacles.yaml'"), std::string::npos)
      << two.err;
}

TEST(RenderCommandTest, BadInputExitsTwo) {
  EXPECT_EQ(RunDynav("render").status, 2);
  EXPECT_EQ(RunDynav("render worlds/paper/table1-sparse.yaml --planner Z").status, 2);
  EXPECT_EQ(RunDynav("render worlds/paper/table1-sparse.yaml --size 5").status, 2);
  EXPECT_EQ(RunDynav("render --help").status, 0);
}

TEST(PaperCommandTest, WritesTablesComparisonAndFigures) {
  const auto out = FreshTempDir("paper");
  const auto r = RunDynav("paper --runs 6 --size 200 --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string index = ReadFile(out / "index.md");
  for (const char* table : {"| I |", "| II |", "| III |", "| IV |"}) EXPECT_NE(index.find(table), std::string::npos);
  EXPECT_NE(index.find("The paper's orderings"), std::string::npos);
  // Every published metric, from worlds/paper/paper_runs.csv: 4 tables x 2
  // planners x 7, less Table III B's 2 undefined, plus 4 shares and 2 ratios.
  EXPECT_NE(index.find("## Every metric the paper publishes"), std::string::npos);
  EXPECT_NE(index.find("| III | A/B | A's mean distance over B's | 52.5 % (20) |"), std::string::npos) << index;
  // C and O beside A and B, and the oracle's bound checked over every run.
  EXPECT_NE(index.find("## Beyond the paper: predictive C and the oracle bound O"), std::string::npos);
  EXPECT_NE(index.find("| IV | B vs C |"), std::string::npos);
  EXPECT_NE(index.find("The bound holds when O reaches the goal"), std::string::npos);
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"oracle_bound\": {"), std::string::npos);
  EXPECT_NE(summary.find("\"metrics_tested\": "), std::string::npos) << summary.substr(0, 300);
  EXPECT_NE(summary.find("\"key\": \"same_as_A\""), std::string::npos);
  for (const char* world : {"table1-sparse", "table2-fast-obstacles", "table3-fast-robot", "table4-dense"}) {
    EXPECT_TRUE(std::filesystem::exists(out / world / "runs.csv")) << world;
    EXPECT_TRUE(std::filesystem::exists(out / world / "table.md")) << world;
    bool pair_figure = false;
    for (const auto& e : std::filesystem::directory_iterator(out / world / "figures"))
      pair_figure |= e.path().filename().string().rfind("A-B-C-O-run", 0) == 0;  // the world's planners in order
    EXPECT_TRUE(pair_figure) << world;
  }
}

// Issue 26: `paper --seed 7` over an earlier paper folder kept 18 of seed
// 1's figures beside its own. The folder is now replaced whole: it holds
// exactly the files of a seed 7 paper written afresh, figures included.
TEST(PaperCommandTest, APaperOfAnotherSeedOverAnEarlierOneKeepsNoneOfItsFigures) {
  const auto dir = FreshTempDir("paper-seed");
  const std::string paper = "paper --runs 2 --size 64 --quiet --out ";
  ASSERT_EQ(RunDynav(paper + testing::Quote(dir / "p")).status, 0);
  const auto seed_one = testing::Outputs(dir / "p");
  ASSERT_EQ(RunDynav(paper + testing::Quote(dir / "p") + " --seed 7").status, 0);
  ASSERT_EQ(RunDynav(paper + testing::Quote(dir / "fresh") + " --seed 7").status, 0);
  const auto over = testing::Outputs(dir / "p"), fresh = testing::Outputs(dir / "fresh");
  EXPECT_NE(seed_one, fresh);
  size_t figures = 0;
  for (const auto& [name, bytes] : over) figures += name.find("/figures/") != std::string::npos;
  EXPECT_GT(figures, 0u);
  EXPECT_EQ(over.size(), fresh.size());
  for (const auto& [name, bytes] : over) {
    ASSERT_TRUE(fresh.count(name)) << name << " is not a file of a seed 7 paper";
    EXPECT_TRUE(bytes == fresh.at(name)) << name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dynav
