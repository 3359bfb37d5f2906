// What `run`, `paper` and `merge` share: running a world's batch with a
// progress bar, and the files of a world's output folder.
#pragma once

#include <string>
#include <vector>

#include "dynav/atomic_file.h"
#include "dynav/batch.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav::cli {

// The copy of the world file kept beside its outputs (merge and --resume
// read it back).
inline constexpr char kWorldCopyName[] = "world.yaml";

// RunBatch with a progress bar on stderr (silent when quiet or when stderr
// is not a terminal). options.progress is replaced.
BatchResult RunBatchWithProgress(const WorldDef& world, BatchOptions options, bool quiet);

// runs.csv, timings.csv, summary.md, summary.json and world.yaml (world_text,
// the world file as run).
std::vector<NamedFile> WorldFolderFiles(const WorldDef& world, const std::vector<RunRecord>& records,
                                        const std::string& world_text);

}  // namespace dynav::cli
