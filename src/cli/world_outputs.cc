#include "cli/world_outputs.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "base/text_input.h"
#include "cli/progress_bar.h"
#include "report/report_files.h"
#include "report/sha256.h"
#include "dynav/world_writer.h"

namespace dynav::cli {

namespace fs = std::filesystem;

namespace {

// The map copy's name: the map file's own, unless that is one of the
// folder's other files.
std::string MapCopyName(const WorldDef& world) {
  const std::string name = fs::path(world.arena.map_path).filename().string();
  for (const char* taken : {"runs.csv", "timings.csv", "summary.md", "summary.json", "trace.csv", kWorldCopyName,
                            kManifestName, "RESUME.txt", "table.md"})
    if (name == taken) return "map-" + name;
  return name;
}

}  // namespace

BatchResult RunBatchWithProgress(const WorldDef& world, BatchOptions options, bool quiet) {
  ProgressBar bar(world.name, quiet);
  options.progress = [&bar](int done, int total) { bar.Update(done, total); };
  BatchResult result = RunBatch(world, options);
  bar.Finish();
  const std::string warning = FormatInvalidRunsWarning(world, result.records);
  if (!warning.empty()) std::fprintf(stderr, "dynav: warning: %s\n", warning.c_str());
  return result;
}

std::uintmax_t EstimatedFolderBytes(int runs, size_t planners) {
  constexpr std::uintmax_t kRowBytes = 400;  // a runs.csv row and its timings.csv row, rounded up
  constexpr std::uintmax_t kFixedBytes = 256 * 1024;  // summaries, world.yaml, manifest, a map copy
  return static_cast<std::uintmax_t>(runs) * planners * kRowBytes + kFixedBytes;
}

std::uintmax_t EstimatedTraceBytes(const WorldDef& world, int runs, size_t planners) {
  constexpr std::uintmax_t kTraceRowBytes = 90;  // planner,run,tick,substep,kind,id and six %.10g numbers
  const Cell start = world.robot.start, goal = world.robot.goal;
  const int walk = std::max(std::abs(goal.x - start.x), std::abs(goal.y - start.y)) / std::max(1, world.robot.max_speed);
  const std::uintmax_t ticks = static_cast<std::uintmax_t>(std::min(world.max_ticks, 2 * walk + 10));
  const size_t obstacles = static_cast<size_t>(std::max(0, world.obstacles.AgentCount()));
  const std::uintmax_t bodies = obstacles + 1;
  const std::uintmax_t rows_per_tick = bodies * (static_cast<std::uintmax_t>(world.physics.substeps) + 1);
  return static_cast<std::uintmax_t>(runs) * planners * ticks * rows_per_tick * kTraceRowBytes;
}

std::uintmax_t EstimatedFigureBytes(int figures, int size_px) {
  return static_cast<std::uintmax_t>(figures) * static_cast<std::uintmax_t>(size_px) * static_cast<std::uintmax_t>(size_px);
}

WorldDef WorldAsRunBy(const WorldDef& world, const std::vector<PlannerDef>& planners) {
  return WorldAsRun(world, planners, world.arena.map_path.empty() ? "" : MapCopyName(world));
}

std::vector<ManifestSource> WorldSources(const WorldDef& loaded) {
  std::vector<ManifestSource> sources = {
      {"world", loaded.source_path, Sha256Hex(ReadTextFile(loaded.source_path, "file"))}};
  if (!loaded.arena.map_resolved_path.empty())
    sources.push_back({"map", loaded.arena.map_resolved_path, Sha256OfFile(loaded.arena.map_resolved_path)});
  return sources;
}

Manifest WorldManifest(const std::string& command, const WorldDef& as_run, int shard_index, int shard_count,
                       std::vector<ManifestSource> sources) {
  Manifest m;
  m.command = command;
  m.has_world = true;
  m.world.name = as_run.name;
  m.world.seed = as_run.seed;
  m.world.runs = as_run.runs;
  for (const PlannerDef& p : as_run.planners) m.world.planners.push_back(p.name);
  m.world.shard_index = shard_index;
  m.world.shard_count = shard_count;
  m.sources = std::move(sources);
  return m;
}

void StageWorldFolder(OutputSet* set, const std::string& prefix, const WorldDef& as_run,
                      const std::string& map_source, const std::vector<RunRecord>& records,
                      const std::vector<NamedFile>& extra, const Manifest& manifest) {
  for (const NamedFile& file : FormatWorldReport(as_run, records)) set->Add(prefix + file.name, file.content);
  set->Add(prefix + kWorldCopyName, FormatWorldYaml(as_run));
  if (!map_source.empty()) set->Add(prefix + as_run.arena.map_path, ReadTextFile(map_source, "file"));
  for (const NamedFile& file : extra) set->Add(prefix + file.name, file.content);
  StageManifest(set, prefix, manifest);
}

void StageManifest(OutputSet* set, const std::string& prefix, const Manifest& manifest, const std::string& name) {
  set->Add(prefix + name, FormatManifestJson(manifest, set->StagedPath(prefix), name));
}

}  // namespace dynav::cli
