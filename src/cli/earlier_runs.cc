#include "cli/earlier_runs.h"

#include <algorithm>
#include <map>

#include "dynav/input_error.h"
#include "dynav/report_files.h"
#include "base/text_input.h"

namespace dynav::cli {

EarlierRuns ReadEarlierRuns(const Experiment& now, const std::vector<PlannerDef>& planners,
                            const std::filesystem::path& folder, bool trace) {
  namespace fs = std::filesystem;
  EarlierRuns earlier;
  const fs::path runs_csv = folder / "runs.csv";
  if (!fs::exists(runs_csv)) return earlier;  // nothing to resume: start afresh
  const WorldDef& world = now.world;
  RequireSameExperiment(ReadFolderExperiment(folder.string()), now,
                        {true, true, "--resume continues the same experiment only"});
  earlier.records = ParseRunsCsv(ReadTextFile(runs_csv.string(), "file"), runs_csv.string());
  RequireRunSeeds(world, earlier.records, runs_csv.string());
  if (fs::exists(folder / "timings.csv"))
    ParseTimingsCsv(ReadTextFile((folder / "timings.csv").string(), "file"), (folder / "timings.csv").string(),
                    &earlier.records);
  std::map<int, size_t> planners_done;
  for (const RunRecord& r : earlier.records) {
    const bool selected = std::any_of(planners.begin(), planners.end(),
                                      [&](const PlannerDef& p) { return p.name == r.planner; });
    if (!selected || r.run >= world.runs)
      throw InputError(runs_csv.string(), "holds planner " + r.planner + " run " + std::to_string(r.run) +
                                              ", outside this command's --runs and --planners");
    ++planners_done[r.run];
  }
  for (const auto& [run, count] : planners_done)
    if (count == planners.size()) earlier.done.insert(run);
  // Keep only whole run indices, so the batch redoes any half-written one.
  std::vector<RunRecord> whole;
  for (const RunRecord& r : earlier.records)
    if (earlier.done.count(r.run)) whole.push_back(r);
  earlier.records = std::move(whole);
  if (trace && fs::exists(folder / "trace.csv")) earlier.trace_csv = ReadTextFile((folder / "trace.csv").string(), "file");
  return earlier;
}

}  // namespace dynav::cli
