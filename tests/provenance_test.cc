// Manifests end to end: every output folder has one whose digests hold (the
// system's sha256sum recomputes them), its world as run repeats the runs,
// and merge and --resume refuse to mix experiments.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_runner.h"
#include "report/experiment_check.h"
#include "dynav/input_error.h"
#include "dynav/world_loader.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using testing::Quote;
using testing::ReadFile;
using testing::RunDynav;

const std::string kWorld = "worlds/paper/table1-sparse.yaml";

std::string Sha256sum(const fs::path& file) {
  FILE* pipe = popen(("sha256sum " + Quote(file)).c_str(), "r");
  char hex[65] = {};
  const size_t n = pipe ? std::fread(hex, 1, 64, pipe) : 0;
  if (pipe) pclose(pipe);
  return n == 64 ? hex : "";
}

// Parses folder/name and checks every digest and size it lists; returns it.
nlohmann::json CheckManifest(const fs::path& folder, const std::string& name = "manifest.json") {
  const nlohmann::json m = nlohmann::json::parse(ReadFile(folder / name));
  EXPECT_FALSE(m.at("dynav").at("version").get<std::string>().empty());
  EXPECT_FALSE(m.at("dynav").at("commit").get<std::string>().empty());
  EXPECT_GT(m.at("command_line").size(), 1u);
  EXPECT_GE(m.at("cores").get<int>(), 1);
  EXPECT_LE(m.at("started").get<std::string>(), m.at("finished").get<std::string>());
  for (const nlohmann::json& out : m.at("outputs")) {
    const fs::path file = folder / out.at("file").get<std::string>();
    EXPECT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(out.at("sha256").get<std::string>(), Sha256sum(file)) << file;
    EXPECT_EQ(out.at("bytes").get<std::uintmax_t>(), fs::file_size(file)) << file;
  }
  for (const nlohmann::json& source : m.at("sources")) {
    const fs::path path = source.at("path").get<std::string>();
    const fs::path file = path.is_absolute() ? path : fs::path(m.at("cwd").get<std::string>()) / path;
    if (source.at("role") != "shard") EXPECT_EQ(source.at("sha256").get<std::string>(), Sha256sum(file)) << file;
  }
  return m;
}

// Every regular file under folder but the manifest itself.
std::set<std::string> FilesIn(const fs::path& folder, const std::string& manifest = "manifest.json") {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file() && fs::relative(e.path(), folder) != manifest)
      files.insert(fs::relative(e.path(), folder).generic_string());
  return files;
}

std::set<std::string> Listed(const nlohmann::json& m) {
  std::set<std::string> files;
  for (const nlohmann::json& out : m.at("outputs")) files.insert(out.at("file").get<std::string>());
  return files;
}

TEST(Provenance, RunManifestHoldsAndItsWorldAsRunRepeatsTheRuns) {
  const auto dir = FreshTempDir("prov-run");
  ASSERT_EQ(RunDynav("run " + kWorld + " --runs 4 --seed 5 --quiet --out " + Quote(dir / "first")).status, 0);
  const fs::path folder = dir / "first" / "table1-sparse";
  const nlohmann::json m = CheckManifest(folder);
  EXPECT_EQ(Listed(m), FilesIn(folder));
  EXPECT_EQ(m.at("command"), "run");
  EXPECT_EQ(m.at("world").at("seed"), "5");
  EXPECT_EQ(m.at("world").at("runs"), 4);
  EXPECT_EQ(m.at("world").at("planners"), nlohmann::json::array({"A", "B", "C", "O"}));
  EXPECT_EQ(m.at("world").at("shard"), "1/1");
  EXPECT_EQ(m.at("sources").at(0).at("path"), kWorld);
  // The copy is the world as run: the overrides are in it.
  const WorldDef as_run = LoadWorld((folder / "world.yaml").string());
  EXPECT_EQ(as_run.seed, 5u);
  EXPECT_EQ(as_run.runs, 4);
  // Running it again, with no options, repeats runs.csv byte for byte.
  ASSERT_EQ(RunDynav("run " + Quote(folder / "world.yaml") + " --quiet --out " + Quote(dir / "again")).status, 0);
  EXPECT_EQ(ReadFile(dir / "again" / "table1-sparse" / "runs.csv"), ReadFile(folder / "runs.csv"));
  EXPECT_EQ(ReadFile(dir / "again" / "table1-sparse" / "world.yaml"), ReadFile(folder / "world.yaml"));
}

TEST(Provenance, MapWorldFolderCarriesItsMapAndRepeats) {
  const auto dir = FreshTempDir("prov-map");
  ASSERT_EQ(RunDynav("run worlds/maps-den312d.yaml --runs 2 --planners A --quiet --out " + Quote(dir / "a")).status, 0);
  const fs::path folder = dir / "a" / "maps-den312d";
  const nlohmann::json m = CheckManifest(folder);
  EXPECT_EQ(ReadFile(folder / "den312d.map"), ReadFile(DYNAV_SOURCE_DIR "/worlds/maps/den312d.map"));
  ASSERT_EQ(m.at("sources").size(), 2u);
  EXPECT_EQ(m.at("sources").at(1).at("role"), "map");
  EXPECT_EQ(m.at("world").at("planners"), nlohmann::json::array({"A"}));
  ASSERT_EQ(RunDynav("run " + Quote(folder / "world.yaml") + " --quiet --out " + Quote(dir / "b")).status, 0);
  EXPECT_EQ(ReadFile(dir / "b" / "maps-den312d" / "runs.csv"), ReadFile(folder / "runs.csv"));
}

TEST(Provenance, MergedPaperAndRenderedFoldersHaveManifestsThatHold) {
#ifndef DYNAV_HAVE_RENDER
  GTEST_SKIP() << "dynav is built without its renderer (DYNAV_BUILD_RENDER=OFF)";
#endif
  const auto dir = FreshTempDir("prov-all");
  const std::string world = kWorld + " --runs 4 --quiet";
  ASSERT_EQ(RunDynav("run " + world + " --shard 1/2 --out " + Quote(dir / "s1")).status, 0);
  ASSERT_EQ(RunDynav("run " + world + " --shard 2/2 --out " + Quote(dir / "s2")).status, 0);
  const nlohmann::json shard = CheckManifest(dir / "s2" / "table1-sparse");
  EXPECT_EQ(shard.at("world").at("shard"), "2/2");
  ASSERT_EQ(RunDynav("merge --out " + Quote(dir / "m") + " " + Quote(dir / "s1") + " " + Quote(dir / "s2")).status, 0);
  const nlohmann::json merged = CheckManifest(dir / "m" / "table1-sparse");
  EXPECT_EQ(merged.at("command"), "merge");
  EXPECT_EQ(merged.at("sources").size(), 2u);
  EXPECT_EQ(merged.at("sources").at(1).at("sha256"), Sha256sum(dir / "s2" / "table1-sparse" / "manifest.json"));
  EXPECT_EQ(Listed(merged), FilesIn(dir / "m" / "table1-sparse"));

  const auto paper = RunDynav("paper --runs 2 --size 64 --quiet --out " + Quote(dir / "paper"));
  ASSERT_EQ(paper.status, 0) << paper.err;
  const nlohmann::json top = CheckManifest(dir / "paper");
  EXPECT_EQ(Listed(top), FilesIn(dir / "paper"));  // index.md, every table's files and figures
  EXPECT_EQ(top.at("sources").size(), 4u);
  for (const char* table : {"table1-sparse", "table2-fast-obstacles", "table3-fast-robot", "table4-dense"}) {
    const nlohmann::json m = CheckManifest(dir / "paper" / table);
    EXPECT_EQ(Listed(m), FilesIn(dir / "paper" / table)) << table;
    EXPECT_EQ(m.at("world").at("runs"), 2) << table;
  }

  const auto render = RunDynav("render " + kWorld + " --run 1 --planner B --size 64 --gif --out " + Quote(dir / "r"));
  ASSERT_EQ(render.status, 0) << render.err;
  const nlohmann::json drawn = CheckManifest(dir / "r" / "table1-sparse", "B-run1.manifest.json");
  EXPECT_EQ(Listed(drawn), (std::set<std::string>{"B-run1.gif", "B-run1.png"}));
}

TEST(Provenance, MergeOfTwoSeedsExitsTwoNamingTheFieldAndBothFolders) {
  const auto dir = FreshTempDir("prov-mixed");
  const std::string world = "run " + kWorld + " --runs 4 --quiet";
  ASSERT_EQ(RunDynav(world + " --shard 1/2 --seed 5 --out " + Quote(dir / "s1")).status, 0);
  ASSERT_EQ(RunDynav(world + " --shard 2/2 --seed 6 --out " + Quote(dir / "s2")).status, 0);
  const auto r = RunDynav("merge " + Quote(dir / "s1") + " " + Quote(dir / "s2") + " --out " + Quote(dir / "m"));
  EXPECT_EQ(r.status, 2);
  const std::string s1 = (dir / "s1" / "table1-sparse").string(), s2 = (dir / "s2" / "table1-sparse").string();
  EXPECT_EQ(r.err, s2 + ": error: seed differs: 6 in " + s2 + ", 5 in " + s1 +
                       " (merge joins the shards of one experiment only)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir / "m"));
}

TEST(Provenance, MergeRefusesOtherPlannersOtherDynavAndChangedRows) {
  const auto dir = FreshTempDir("prov-refuse");
  const std::string world = "run " + kWorld + " --runs 4 --quiet";
  ASSERT_EQ(RunDynav(world + " --shard 1/2 --out " + Quote(dir / "s1")).status, 0);
  ASSERT_EQ(RunDynav(world + " --shard 2/2 --planners A --out " + Quote(dir / "a")).status, 0);
  auto merge = [&](const std::string& other) {
    return RunDynav("merge --out " + Quote(dir / "m") + " " + Quote(dir / "s1") + " " + Quote(dir / other));
  };
  auto r = merge("a");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: planners differs: A in"), std::string::npos) << r.err;

  // Another build of dynav: the manifest names another commit.
  ASSERT_EQ(RunDynav(world + " --shard 2/2 --out " + Quote(dir / "v")).status, 0);
  const fs::path manifest = dir / "v" / "table1-sparse" / "manifest.json";
  nlohmann::json m = nlohmann::json::parse(ReadFile(manifest));
  m["dynav"]["commit"] = "0123456789ab";
  { std::ofstream(manifest) << m.dump(2); }
  r = merge("v");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: dynav version differs: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0123456789ab in " + (dir / "v" / "table1-sparse").string()), std::string::npos) << r.err;

  // A row edited after dynav wrote it no longer has the manifest's digest.
  ASSERT_EQ(RunDynav(world + " --shard 2/2 --out " + Quote(dir / "e")).status, 0);
  const fs::path runs = dir / "e" / "table1-sparse" / "runs.csv";
  std::string rows = ReadFile(runs);
  rows.back() = ' ';
  { std::ofstream(runs) << rows << "\n"; }
  r = merge("e");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("runs.csv: error: differs from the SHA-256 in"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m"));
}

TEST(Provenance, ResumeIntoAFolderOfAnotherSeedExitsTwo) {
  const auto dir = FreshTempDir("prov-resume");
  const std::string world = "run " + kWorld + " --runs 3 --quiet --out " + Quote(dir);
  ASSERT_EQ(RunDynav(world + " --seed 5").status, 0);
  const auto before = ReadFile(dir / "table1-sparse" / "runs.csv");
  const auto r = RunDynav(world + " --resume");  // the world's own seed, 1
  EXPECT_EQ(r.status, 2);
  const std::string folder = (dir / "table1-sparse").string();
  EXPECT_EQ(r.err, folder + ": error: seed differs: 5 in " + folder +
                       ", 1 in this command (--resume continues the same experiment only)\n");
  EXPECT_EQ(ReadFile(dir / "table1-sparse" / "runs.csv"), before);
  // Another shard is another experiment's folder too.
  const auto shard = RunDynav(world + " --seed 5 --shard 1/2 --resume");
  EXPECT_EQ(shard.status, 2);
  EXPECT_NE(shard.err.find("error: shard differs: 1/1 in"), std::string::npos) << shard.err;
}

TEST(Provenance, MergeRefusesARowWhoseSeedIsNotItsRunsEvenWithAMatchingDigest) {
  const auto dir = FreshTempDir("prov-row-seed");
  const std::string world = "run " + kWorld + " --runs 4 --quiet";
  ASSERT_EQ(RunDynav(world + " --shard 1/2 --out " + Quote(dir / "s1")).status, 0);
  ASSERT_EQ(RunDynav(world + " --shard 2/2 --out " + Quote(dir / "s2")).status, 0);
  // Rows pasted in from another experiment, with the manifest made to agree.
  const fs::path folder = dir / "s2" / "table1-sparse";
  std::string rows = ReadFile(folder / "runs.csv");
  const size_t row = rows.find("\ntable1-sparse,A,1,") + 1;
  const size_t seed = rows.find(',', rows.find(",1,", row) + 1) + 1;
  rows.replace(seed, rows.find(',', seed) - seed, "42");
  { std::ofstream(folder / "runs.csv") << rows; }
  nlohmann::json m = nlohmann::json::parse(ReadFile(folder / "manifest.json"));
  for (nlohmann::json& out : m["outputs"])
    if (out["file"] == "runs.csv") out["sha256"] = Sha256sum(folder / "runs.csv");
  { std::ofstream(folder / "manifest.json") << m.dump(2); }
  const auto r = RunDynav("merge --out " + Quote(dir / "m") + " " + Quote(dir / "s1") + " " + Quote(dir / "s2"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind((folder / "runs.csv").string() + ": error: seed differs: planner A run 1 has seed 42, ", 0), 0u)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "m"));
}

TEST(Provenance, RowsWhoseSeedIsNotTheirRunsAreRefused) {
  WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/" + kWorld);
  RunRecord row;
  row.planner = "A";
  row.run = 2;
  row.seed = 12345;
  try {
    RequireRunSeeds(world, {row}, "s/runs.csv");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s/runs.csv: error: seed differs: planner A run 2 has seed 12345", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace dynav
