// What `run`, `paper` and `merge` share: running a world's batch with a
// progress bar, and the files of a world's output folder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dynav/atomic_file.h"
#include "dynav/batch.h"
#include "report/manifest.h"
#include "report/output_set.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav::cli {

// The copy of the world as run kept beside its outputs (merge and --resume
// read it back).
inline constexpr char kWorldCopyName[] = "world.yaml";
inline constexpr char kManifestName[] = "manifest.json";

// RunBatch with a progress bar on stderr (silent when quiet or when stderr
// is not a terminal). options.progress is replaced. When runs ended invalid,
// one warning on stderr (even when quiet) counts them and gives the first
// one's message.
BatchResult RunBatchWithProgress(const WorldDef& world, BatchOptions options, bool quiet);

// About how many bytes a folder of runs x planners rows takes (runs.csv,
// timings.csv and the rest; traces and figures apart, below), for the free
// space check before any run (CheckOutputTarget).
std::uintmax_t EstimatedFolderBytes(int runs, size_t planners);

// About how many bytes world's trace.csv takes for runs x planners runs: a
// row per body and substep boundary of each tick, over twice the ticks of
// a straight walk to the goal (at most max_ticks).
std::uintmax_t EstimatedTraceBytes(const WorldDef& world, int runs, size_t planners);

// About how many bytes `figures` figures (PNGs or GIFs) of size_px take: a
// byte a pixel, well above what the renderer's PNGs need.
std::uintmax_t EstimatedFigureBytes(int figures, int size_px);

// The world as a command runs it (dynav/world_writer.h): the selected
// planners, and the map named by the copy kept beside the outputs.
WorldDef WorldAsRunBy(const WorldDef& world, const std::vector<PlannerDef>& planners);

// The sources a world was read from: its file, and its map when it has one.
std::vector<ManifestSource> WorldSources(const WorldDef& loaded);

// The manifest of one world's folder (command name, world as run, shard).
Manifest WorldManifest(const std::string& command, const WorldDef& as_run, int shard_index, int shard_count,
                       std::vector<ManifestSource> sources);

// Stages a world's folder into set under prefix ("" or "NAME/"): runs.csv,
// timings.csv, summary.md, summary.json, world.yaml (as_run written out),
// the map copy, the extra files, and manifest.json last, over all of them.
// map_source is the map file to copy ("" when the world has none).
void StageWorldFolder(OutputSet* set, const std::string& prefix, const WorldDef& as_run,
                      const std::string& map_source, const std::vector<RunRecord>& records,
                      const std::vector<NamedFile>& extra, const Manifest& manifest);

// manifest.json over every file staged so far under prefix.
void StageManifest(OutputSet* set, const std::string& prefix, const Manifest& manifest,
                   const std::string& name = kManifestName);

}  // namespace dynav::cli
