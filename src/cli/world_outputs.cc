#include "cli/world_outputs.h"

#include "cli/progress_bar.h"
#include "dynav/report_files.h"

namespace dynav::cli {

BatchResult RunBatchWithProgress(const WorldDef& world, BatchOptions options, bool quiet) {
  ProgressBar bar(world.name, quiet);
  options.progress = [&bar](int done, int total) { bar.Update(done, total); };
  BatchResult result = RunBatch(world, options);
  bar.Finish();
  return result;
}

std::vector<NamedFile> WorldFolderFiles(const WorldDef& world, const std::vector<RunRecord>& records,
                                        const std::string& world_text) {
  std::vector<NamedFile> files = FormatWorldReport(world, records);
  files.push_back({kWorldCopyName, world_text});
  return files;
}

}  // namespace dynav::cli
