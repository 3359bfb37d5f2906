// Reading back the folder of an interrupted `dynav run` or `dynav sweep`
// for --resume (docs/CLUSTER.md).
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "report/experiment_check.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav::cli {

// The note an interrupted command leaves in its folder.
inline constexpr char kResumeNote[] = "RESUME.txt";

// What an interrupted earlier `dynav run` left in a world's folder.
struct EarlierRuns {
  std::vector<RunRecord> records;
  std::string trace_csv;
  std::set<int> done;  // run indices finished for every selected planner
};

// Reads the folder of an earlier, interrupted run of the same command, and
// checks it was made by the same dynav, world as run, seed, planners, shard
// and --trace (InputError otherwise). A folder without runs.csv gives
// nothing. With a journal_fingerprint (JournalFingerprint), the rows of the
// journal at journal (run_journal.h) are added; and when that journal has
// rows, or killed_here says a journal of this command's set is beside it, a
// folder of another experiment is passed over instead of refused: it is
// what this command, killed, had not yet replaced.
EarlierRuns ReadEarlierRuns(const Experiment& now, const std::vector<PlannerDef>& planners,
                            const std::filesystem::path& folder, bool trace,
                            const std::filesystem::path& journal = {}, const std::string& journal_fingerprint = "",
                            bool killed_here = false);

}  // namespace dynav::cli
