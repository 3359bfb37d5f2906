#include "report/experiment_check.h"

#include <filesystem>

#include "base/text_input.h"
#include "dynav/input_error.h"
#include "report/sha256.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "base/random.h"

namespace dynav {

namespace fs = std::filesystem;

Experiment ReadFolderExperiment(const std::string& folder) {
  const ManifestRecord manifest = ReadManifest((fs::path(folder) / "manifest.json").string());
  // Every file merge and --resume read back must be the one dynav wrote.
  for (const char* name : {"world.yaml", "runs.csv", "timings.csv", "trace.csv"}) {
    const std::string path = (fs::path(folder) / name).string();
    const auto listed = manifest.output_sha256.find(name);
    const bool required = std::string(name) == "world.yaml" || std::string(name) == "runs.csv";
    if (listed == manifest.output_sha256.end() && !required) {
      if (fs::exists(path)) throw InputError(path, "is not listed in " + manifest.path + ": it was not written with the rest");
      continue;
    }
    if (listed == manifest.output_sha256.end())
      throw InputError(manifest.path, std::string("lists no ") + name + ": not the manifest of a run's folder");
    if (!fs::exists(path)) throw InputError(path, "is listed in " + manifest.path + " but missing");
    if (Sha256Hex(ReadTextFile(path, "file")) != listed->second)
      throw InputError(path, "differs from the SHA-256 in " + manifest.path +
                                 ": it was changed after dynav wrote it");
  }
  Experiment e;
  e.where = folder;
  e.world = LoadWorld((fs::path(folder) / "world.yaml").string());
  e.version = manifest.version;
  e.commit = manifest.commit;
  e.shard_index = manifest.shard_index;
  e.shard_count = manifest.shard_count;
  e.partial = manifest.partial;
  return e;
}

void RequireSameExperiment(const Experiment& a, const Experiment& b, const SameExperimentRules& rules) {
  auto fail = [&](const std::string& field, const std::string& in_a, const std::string& in_b) {
    throw InputError(a.where, field + " differs: " + in_a + " in " + a.where + ", " + in_b + " in " + b.where +
                                  " (" + rules.purpose + ")");
  };
  if (a.version != b.version || a.commit != b.commit)
    fail("dynav version", a.version + " " + a.commit, b.version + " " + b.commit);
  auto shard = [](const Experiment& e) { return std::to_string(e.shard_index) + "/" + std::to_string(e.shard_count); };
  if (rules.same_shard && shard(a) != shard(b)) fail("shard", shard(a), shard(b));
  WorldDef world_b = b.world;
  if (rules.runs_may_grow && b.world.runs >= a.world.runs) world_b.runs = a.world.runs;
  const FieldDifference d = FirstDifference(a.world, world_b);
  if (d.name.empty()) return;
  // Planners are one field to the user (--planners), not a list of keys.
  if (d.name.rfind("planners.", 0) == 0 || d.name.rfind("reference.", 0) == 0) {
    auto names = [](const WorldDef& w) {
      std::string list;
      for (const PlannerDef& p : w.planners) list += (list.empty() ? "" : ",") + p.name;
      return list;
    };
    if (names(a.world) != names(b.world)) fail("planners", names(a.world), names(b.world));
  }
  fail(d.name, d.a, d.b);
}

void RequireRunSeeds(const WorldDef& world, const std::vector<RunRecord>& records, const std::string& file) {
  for (const RunRecord& r : records) {
    const std::uint64_t expected = RunSeed(world.seed, static_cast<std::uint64_t>(r.run));
    if (r.seed != expected)
      throw InputError(file, "seed differs: planner " + r.planner + " run " + std::to_string(r.run) + " has seed " +
                                 std::to_string(r.seed) + ", but run " + std::to_string(r.run) + " of world seed " +
                                 std::to_string(world.seed) + " has seed " + std::to_string(expected) +
                                 " (the rows were made with another seed)");
  }
}

}  // namespace dynav
