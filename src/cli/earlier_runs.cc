#include "cli/earlier_runs.h"

#include <algorithm>
#include <map>

#include "cli/run_journal.h"
#include "dynav/input_error.h"
#include "report/report_files.h"
#include "base/text_input.h"

namespace dynav::cli {

namespace {

namespace fs = std::filesystem;

// runs.csv and timings.csv of the folder, checked against this command.
std::vector<RunRecord> ReadFolderRuns(const Experiment& now, const fs::path& folder, bool trace,
                                      std::string* trace_csv) {
  const fs::path runs_csv = folder / "runs.csv";
  RequireSameExperiment(ReadFolderExperiment(folder.string()), now,
                        {true, true, "--resume continues the same experiment only"});
  std::vector<RunRecord> records = ParseRunsCsv(ReadTextFile(runs_csv.string(), "file"), runs_csv.string());
  if (fs::exists(folder / "timings.csv"))
    ParseTimingsCsv(ReadTextFile((folder / "timings.csv").string(), "file"), (folder / "timings.csv").string(),
                    &records);
  // A trace covers the runs of the command that wrote it: adding or dropping
  // --trace on resume would leave one of part of the runs, listed as whole.
  const bool traced = fs::exists(folder / "trace.csv");
  if (trace != traced)
    throw InputError(folder.string(), std::string("was run ") + (traced ? "with" : "without") +
                                          " --trace; --resume continues the same command only (" +
                                          (traced ? "add" : "drop") + " --trace, or run afresh without --resume)");
  if (trace) *trace_csv = ReadTextFile((folder / "trace.csv").string(), "file");
  return records;
}

}  // namespace

EarlierRuns ReadEarlierRuns(const Experiment& now, const std::vector<PlannerDef>& planners, const fs::path& folder,
                            bool trace, const fs::path& journal, const std::string& journal_fingerprint,
                            bool killed_here) {
  EarlierRuns earlier;
  const WorldDef& world = now.world;
  const fs::path runs_csv = folder / "runs.csv";
  std::vector<RunRecord> journaled;
  if (!journal_fingerprint.empty()) journaled = ReadJournal(journal, journal_fingerprint);
  if (fs::exists(runs_csv)) {
    try {
      earlier.records = ReadFolderRuns(now, folder, trace, &earlier.trace_csv);
    } catch (const InputError&) {
      // This command killed (kill -9) while the folder still held an earlier
      // experiment: its journal holds every row to continue from.
      if (journaled.empty() && !killed_here) throw;
    }
  }
  // Rows finished after the folder was last written (a kill -9); a row also
  // in runs.csv was journaled before a write that then succeeded.
  std::map<std::pair<std::string, int>, bool> have;
  for (const RunRecord& r : earlier.records) have[{r.planner, r.run}] = true;
  for (RunRecord& r : journaled)
    if (!have.count({r.planner, r.run})) earlier.records.push_back(std::move(r));
  RequireRunSeeds(world, earlier.records, runs_csv.string());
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
  return earlier;
}

}  // namespace dynav::cli
