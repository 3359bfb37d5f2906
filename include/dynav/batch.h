// Running many paired runs of a world, on several threads, optionally as one
// shard of a larger batch.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "dynav/run_record.h"
#include "dynav/simulation.h"
#include "dynav/world_def.h"

namespace dynav {

// The observer of one run of one planner, or null for none; it watches that
// run only.
using RunObserverFactory =
    std::function<std::unique_ptr<RunObserver>(const PlannerDef& planner, int run_index)>;

struct BatchOptions {
  int runs = 20;                      // run indices 0 .. runs-1
  std::vector<std::string> planners;  // names to run; empty means all
  int jobs = 1;                       // worker threads
  // Run only the indices i with i mod shard_count == shard_index - 1.
  int shard_index = 1;
  int shard_count = 1;
  // Makes an observer for each run (traces, frames; e.g. TraceCsvObservers()
  // of dynav/trace_csv.h); empty means none. Called from worker threads.
  RunObserverFactory observer;
  // Run indices already done (e.g. by an interrupted batch); skipped.
  std::set<int> skip_runs;
  // When set and it becomes true, workers start no new run index; the batch
  // returns the indices finished so far (a Ctrl-C).
  const std::atomic<bool>* stop = nullptr;
  // Called after each finished run index (from worker threads, serialised).
  std::function<void(int done, int total)> progress;
  // Called with each finished run index's records (one per planner), before
  // progress and serialised like it: a journal keeps them (src/cli/run_journal.h).
  std::function<void(const std::vector<RunRecord>& run)> finished;
  // Builds each run's planner; empty means CreatePlanner. Called from worker
  // threads, once per run and planner.
  PlannerFactory factory;
};

struct BatchResult {
  // Sorted by (planner, run); every planner for each finished run index.
  std::vector<RunRecord> records;
  // The observers options.observer made, one per record in the order of
  // records (null where it made none); empty without options.observer.
  std::vector<std::unique_ptr<RunObserver>> observers;
  bool interrupted = false;  // options.stop ended the batch early, or a run failed
  // One message per run index that failed the energy guard (in run order);
  // the batch's other runs are finished and in records.
  std::vector<std::string> failures;
  int runs_done = 0;         // run indices finished
  int runs_total = 0;        // run indices this batch had to do
};

// The planners of world named in names (all when names is empty), in the
// world's order. Throws InputError for an unknown name.
std::vector<PlannerDef> SelectPlanners(const WorldDef& world, const std::vector<std::string>& names);

// Runs every selected planner on every run index of the shard. The result is
// the same whatever options.jobs is.
BatchResult RunBatch(const WorldDef& world, const BatchOptions& options);

}  // namespace dynav
