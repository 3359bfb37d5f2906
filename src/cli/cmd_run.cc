// dynav run: simulate worlds and write runs.csv, summaries and traces.
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "base/text_input.h"
#include "cli/arg_parser.h"
#include "cli/plugin_option.h"
#include "cli/earlier_runs.h"
#include "cli/interrupt.h"
#include "cli/run_journal.h"
#include "cli/world_outputs.h"
#include "dynav/atomic_file.h"
#include "dynav/batch.h"
#include "report/build_info.h"
#include "report/experiment_check.h"
#include "dynav/input_error.h"
#include "report/output_set.h"
#include "report/report_files.h"
#include "report/summary.h"
#include "sim/crowd_figures.h"
#include "dynav/trace_csv.h"
#include "dynav/world_loader.h"

namespace dynav::cli {
namespace {

// The world's folder, as one output set with its manifest.
void WriteRunFolder(const std::string& folder, const Experiment& now, const WorldDef& world,
                    const std::vector<RunRecord>& records, const std::vector<NamedFile>& extra,
                    const std::vector<ManifestSource>& sources) {
  OutputSet set(folder);
  StageWorldFolder(&set, "", now.world, world.arena.map_resolved_path, records, extra,
                   WorldManifest("run", now.world, now.shard_index, now.shard_count, sources));
  set.Commit();
}

// After the folder is written; a write that failed leaves the journal for --resume.
void RemoveJournal(std::unique_ptr<RunJournal>* journal, const std::filesystem::path& folder, BatchOptions* options) {
  options->finished = nullptr;
  journal->reset();
  std::error_code ignored;
  std::filesystem::remove(JournalPath(folder), ignored);
}

int RunCommand(const Args& args) {
  ArgParser parser("run WORLD.yaml... [options]",
                   "Simulates every run of each world with each planner and writes\n"
                   "DIR/NAME/runs.csv, timings.csv, summary.md, summary.json and world.yaml\n"
                   "(NAME is the world's name), then prints the summary.");
  long long runs = 0, seed = -1, jobs = 1;
  std::string planners, out = "out", shard;
  bool trace = false, quiet = false, resume = false;
  parser.AddInt("-n,--runs", &runs, "N", "number of runs (default: the world's `runs`)", 1, 1000000);
  parser.AddInt("-s,--seed", &seed, "S", "world seed (default: the world's `seed`)", 0,
                std::numeric_limits<long long>::max());
  parser.AddString("-p,--planners", &planners, "A,B", "planners to run (default: all in the world)");
  parser.AddInt("-j,--jobs", &jobs, "J", "worker threads; the output is the same for every J", 1, 256);
  parser.AddString("-o,--out", &out, "DIR", "output folder");
  parser.AddString("--shard", &shard, "K/N", "run only the run indices i with i mod N == K-1");
  parser.AddFlag("--trace", &trace, "also write trace.csv: every body at every substep");
  parser.AddFlag("--resume", &resume, "continue an interrupted run of the same command in DIR");
  parser.AddFlag("-q,--quiet", &quiet, "no progress bar");
  std::vector<std::string> paths, plugins;
  AddPluginOption(&parser, &plugins);
  parser.AddPositionals("WORLD.yaml", &paths, "world files to run");
  if (!parser.Parse(args)) return kExitOk;
  LoadPlugins(plugins);
  if (paths.empty()) throw InputError("dynav", "run needs at least one WORLD.yaml (see dynav run --help)");

  BatchOptions options;
  options.planners = SplitList(planners);
  options.jobs = static_cast<int>(jobs);
  if (trace) options.observer = TraceCsvObservers();
  if (!shard.empty()) ParseShard(shard, &options.shard_index, &options.shard_count);

  // Read and check every world before running any, so bad input stops the
  // command before it writes anything.
  std::vector<WorldDef> worlds;
  std::vector<std::vector<ManifestSource>> sources;  // digested as read, before any run
  std::set<std::string> names;
  for (const std::string& path : paths) {
    WorldDef world = LoadWorld(path);
    sources.push_back(WorldSources(world));
    if (seed >= 0) world.seed = static_cast<std::uint64_t>(seed);
    if (runs > 0) world.runs = static_cast<int>(runs);
    if (!names.insert(world.name).second)
      throw InputError(path, "another world given also has the name '" + world.name +
                                 "'; each world needs its own output folder");
    SelectPlanners(world, options.planners);  // unknown planner names fail here
    // Before hours of runs: the folder is writable and has room for the rows.
    const size_t planner_count = SelectPlanners(world, options.planners).size();
    CheckOutputTarget((std::filesystem::path(out) / world.name).string(),
                      EstimatedFolderBytes(world.runs, planner_count) +
                          (trace ? EstimatedTraceBytes(world, world.runs, planner_count) : 0));
    worlds.push_back(std::move(world));
  }

  // Ctrl-C or SIGTERM: finish the runs under way, save every finished run,
  // and say how to continue.
  options.stop = InstallInterruptHandlers();
  for (size_t w = 0; w < worlds.size(); ++w) {
    const WorldDef& world = worlds[w];
    const std::filesystem::path folder = std::filesystem::path(out) / world.name;
    const std::vector<PlannerDef> planners = SelectPlanners(world, options.planners);
    const Experiment now{"this command", WorldAsRunBy(world, planners), DynavVersion(), DynavCommit(),
                         options.shard_index, options.shard_count};
    // Finished rows go to a journal as they finish, so a kill -9 loses none
    // (not with --trace: a trace is not journaled, and its runs are redone).
    const std::string fingerprint = trace ? "" : JournalFingerprint(now.world, now.shard_index, now.shard_count);
    const EarlierRuns earlier = resume ? ReadEarlierRuns(now, planners, folder, trace, JournalPath(folder), fingerprint) : EarlierRuns{};
    std::unique_ptr<RunJournal> journal;
    if (!trace) journal = StartJournal(JournalPath(folder), fingerprint, CounterNames(now.world), earlier.records, &options);
    options.runs = world.runs;
    options.skip_runs = earlier.done;
    const BatchResult result = RunBatchWithProgress(world, options, quiet);

    const std::vector<RunRecord> records = MergeRecords({earlier.records, result.records});
    std::vector<NamedFile> files;  // besides the world folder's own
    if (trace) {
      std::vector<std::string> order;
      for (const PlannerDef& p : planners) order.push_back(p.name);
      files.push_back({"trace.csv", MergeTraceCsv(earlier.trace_csv, TraceCsvText(result), order)});
    }
    if (result.interrupted) {
      // A run that failed the energy guard is saved like an interruption:
      // every finished run is kept, the failed ones are named, exit 1.
      std::string note = "dynav run was interrupted: " + std::to_string(result.runs_done) + " of " +
                         std::to_string(result.runs_total) + " run indices of this invocation finished.\n" +
                         "Continue with the same command and --resume.\n";
      for (const std::string& f : result.failures) {
        note += "failed: " + f + "\n";
        std::fprintf(stderr, "dynav: error: %s\n", f.c_str());
      }
      files.push_back({kResumeNote, note});
      WriteRunFolder(folder.string(), now, world, records, files, sources[w]);
      RemoveJournal(&journal, folder, &options);
      std::fprintf(stderr, "dynav: interrupted; %zu finished runs of %s saved in %s/; continue with --resume\n",
                   records.size(), world.name.c_str(), folder.string().c_str());
      return result.failures.empty() ? InterruptExitStatus() : kExitInternal;
    }
    WriteRunFolder(folder.string(), now, world, records, files, sources[w]);  // RESUME.txt goes with the old set
    RemoveJournal(&journal, folder, &options);  // the folder holds every row now
    std::printf("%s", FormatSummaryText(world, Summarize(world, records)).c_str());
    // A crowd's own figures, the robot aside (the same for every planner
    // while the agents do not see the robot): run 0's crowd.
    if (world.obstacles.IsCrowd()) std::printf("  %s", FormatCrowdFigures(0, MeasureCrowd(world, 0)).c_str());
    std::printf("  written to %s/\n%s", folder.string().c_str(), w + 1 < worlds.size() ? "\n" : "");
  }
  return kExitOk;
}

const CommandRegistration kRunRegistration(
    {"run", "simulate worlds and write runs.csv, summary.md, summary.json", RunCommand});

}  // namespace
}  // namespace dynav::cli
