// The journal of a world's batch: each finished run index is appended as it
// finishes, so a kill -9 loses no finished run (docs/ROBUSTNESS.md,
// "Checkpoints"), and --resume continues from it.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dynav/batch.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav::cli {

// PARENT/.NAME.journal beside the world folder PARENT/NAME: hidden, like a
// staging folder, so merge and the folder's manifest never see it.
std::filesystem::path JournalPath(const std::filesystem::path& folder);

// PARENT/.NAME.journals/ beside an output folder PARENT/NAME that holds
// several worlds' batches (a sweep's cells, a paper's tables): one journal
// per world in it, MEMBER.journal, in the format of RunJournal. Outside the
// folder, so swapping the folder in (output_set.h) never takes it along.
std::filesystem::path JournalFolder(const std::filesystem::path& folder);

// Whether JournalFolder(folder) holds a journal: a sweep or paper into
// folder was killed or failed since the folder was last written whole.
bool HasJournals(const std::filesystem::path& folder);

// Removes JournalFolder(folder) (best effort): once the folder holds every
// finished row, or when a command without --resume starts afresh.
void RemoveJournalFolder(const std::filesystem::path& folder);

// What a journal belongs to: the world as run (its YAML's SHA-256), the
// shard and dynav's commit; a journal of anything else is refused on resume.
std::string JournalFingerprint(const WorldDef& as_run, int shard_index, int shard_count);

// Writes a new journal (the fingerprint, runs.csv's header with the world's
// counter columns (CounterNames), then the rows already done, which
// --resume read back) when there are such rows or at the first Append, so a
// batch that fails before any run leaves nothing; then appends to it. Each line is a runs.csv row
// followed by its two timings.csv figures; lines are written at once and
// fdatasync'd at most every kSyncSeconds, so a kill loses nothing written and
// a power cut at most that interval.
class RunJournal {
 public:
  static constexpr double kSyncSeconds = 2.0;
  RunJournal(const std::filesystem::path& path, const std::string& fingerprint,
             const std::vector<std::string>& counter_columns, const std::vector<RunRecord>& done);
  ~RunJournal();
  RunJournal(const RunJournal&) = delete;
  RunJournal& operator=(const RunJournal&) = delete;

  void Append(const std::vector<RunRecord>& records);

 private:
  void Open();
  void Write(const std::string& text);
  std::string path_;
  std::vector<std::string> counter_columns_;
  std::string start_;  // what Open() writes
  int fd_ = -1;
  std::chrono::steady_clock::time_point last_sync_;
};

// A RunJournal at path started from done, and options->finished set to
// append each finished run index to it: the batch's rows reach the journal
// as they finish. Reset options->finished before the journal is destroyed.
std::unique_ptr<RunJournal> StartJournal(const std::filesystem::path& path, const std::string& fingerprint,
                                         const std::vector<std::string>& counter_columns,
                                         const std::vector<RunRecord>& done, BatchOptions* options);

// The records of the journal's whole lines (a line cut by a kill is dropped);
// none when it is missing. One of another fingerprint is an InputError.
std::vector<RunRecord> ReadJournal(const std::filesystem::path& path, const std::string& fingerprint);

}  // namespace dynav::cli
