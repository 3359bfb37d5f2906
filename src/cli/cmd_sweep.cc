// dynav sweep: a grid of worlds made by varying keys of one world file,
// with sweep.csv, plots and report.html (docs/SWEEPS.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cli/arg_parser.h"
#include "cli/plugin_option.h"
#include "cli/earlier_runs.h"
#include "cli/interrupt.h"
#include "cli/run_journal.h"
#include "cli/shard_merge.h"
#include "cli/sweep_grid.h"
#include "cli/sweep_plots.h"
#include "cli/sweep_slurm.h"
#include "cli/world_outputs.h"
#include "dynav/batch.h"
#include "report/build_info.h"
#include "report/experiment_check.h"
#include "report/html_report.h"
#include "dynav/input_error.h"
#include "report/output_set.h"
#include "report/report_files.h"
#include "report/sweep_report.h"
#include "dynav/world_loader.h"
#include "base/number_format.h"
#include "base/text_input.h"

namespace dynav::cli {
namespace {

namespace fs = std::filesystem;

// The worlds of the base world's folder that carry the paper's numbers
// (worlds/paper/): a cell equal to one of them is a point of the paper's.
std::vector<WorldDef> PaperWorldsBeside(const std::string& world_path) {
  std::vector<WorldDef> worlds;
  std::error_code error;
  const fs::path folder = fs::path(world_path).parent_path().empty() ? "." : fs::path(world_path).parent_path();
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    try {
      WorldDef world = LoadWorld(file.string());
      if (!world.reference.table.empty()) worlds.push_back(std::move(world));
    } catch (const InputError&) {
      // Not a world file of ours; the sweep does not depend on it.
    }
  }
  return worlds;
}

// One cell, read and checked, before any run.
struct CellPlan {
  SweepCell cell;
  WorldDef world;  // overrides, --seed, --runs and the paper reference applied
  std::vector<PlannerDef> planners;
  std::string paper_world;
};

struct SweepOptions {
  std::string world_path;
  std::vector<std::string> vary;
  std::vector<std::string> plugins;  // --plugin, loaded before the world is read
  long long runs = 0, seed = -1, jobs = 1, slurm = 0;
  std::string planners, out = "out/sweep", shard;
  bool resume = false, quiet = false, merge = false, no_plots = false;
  std::vector<std::string> shard_dirs;  // with --merge
};

std::vector<CellPlan> PlanCells(const SweepOptions& o, const std::vector<SweepAxis>& axes) {
  const std::vector<WorldDef> paper_worlds = PaperWorldsBeside(o.world_path);
  std::vector<CellPlan> plans;
  for (const SweepCell& cell : SweepCells(axes)) {
    CellPlan plan;
    plan.cell = cell;
    plan.world = LoadWorld(o.world_path, cell.overrides);
    // Only a cell that is a paper world is compared with the paper.
    ReferenceDef reference;
    for (const WorldDef& paper : paper_worlds)
      if (SameWorldButRuns(plan.world, paper)) {
        reference = paper.reference;
        plan.paper_world = paper.name;
        break;
      }
    plan.world.reference = reference;
    // The base world's seed in every cell: a cell equal to the base world is
    // `dynav run` of it, and cells share their runs' random streams.
    if (o.seed >= 0) plan.world.seed = static_cast<std::uint64_t>(o.seed);
    if (o.runs > 0) plan.world.runs = static_cast<int>(o.runs);
    plan.planners = SelectPlanners(plan.world, SplitList(o.planners));
    plans.push_back(std::move(plan));
  }
  return plans;
}

// The arguments every shard and the merge repeat (--slurm).
std::vector<std::string> SharedArgs(const SweepOptions& o) {
  std::vector<std::string> args = {fs::absolute(o.world_path).lexically_normal().string()};
  for (const std::string& v : o.vary) args.insert(args.end(), {"--vary", v});
  for (const std::string& p : o.plugins)
    args.insert(args.end(), {"--plugin", fs::absolute(p).lexically_normal().string()});
  if (o.runs > 0) args.insert(args.end(), {"--runs", std::to_string(o.runs)});
  if (o.seed >= 0) args.insert(args.end(), {"--seed", std::to_string(o.seed)});
  if (!o.planners.empty()) args.insert(args.end(), {"--planners", o.planners});
  args.insert(args.end(), {"--jobs", std::to_string(o.jobs)});
  if (o.no_plots) args.push_back("--no-plots");
  return args;
}

int WriteSlurmScripts(const SweepOptions& o, const std::string& world_name) {
  SlurmSweep s;
  std::error_code error;
  s.dynav = fs::read_symlink("/proc/self/exe", error).string();
  s.workdir = fs::current_path().string();
  s.args = SharedArgs(o);
  s.out = fs::absolute(o.out).lexically_normal().string();
  s.shards = static_cast<int>(o.slurm);
  s.cpus = static_cast<int>(o.jobs);
  s.job_name = "dynav-sweep-" + world_name;
  CheckOutputFolder(o.out);
  OutputSet set(o.out);
  set.Add("sweep.sbatch", FormatSlurmArray(s));
  set.Add("merge.sh", FormatSlurmMerge(s));
  set.Add("logs/README", "The Slurm logs of sweep.sbatch (shard-K.log) and merge.sh (merge.log).\n");
  Manifest top;
  top.command = "sweep --slurm";
  StageManifest(&set, "", top);
  set.Commit();
  fs::permissions(fs::path(o.out) / "merge.sh", fs::perms::owner_exec, fs::perm_options::add, error);
  std::printf("wrote %s/sweep.sbatch (%d array tasks) and %s/merge.sh\nsubmit:  jid=$(sbatch --parsable %s/sweep.sbatch)\n"
              "         sbatch --dependency=afterok:$jid %s/merge.sh\nresults: %s/sweep/\n",
              s.out.c_str(), s.shards, s.out.c_str(), s.out.c_str(), s.out.c_str(), s.out.c_str());
  return kExitOk;
}

// Joins each cell's shards (from --merge folders) and checks them against
// the cell as this command reads it.
std::vector<RunRecord> MergeCell(const CellPlan& plan, const std::vector<std::string>& shard_dirs,
                                 std::vector<ManifestSource>* sources) {
  std::vector<fs::path> folders;
  for (const std::string& dir : shard_dirs) {
    const fs::path folder = fs::path(dir) / "cells" / plan.cell.folder;
    if (!fs::exists(folder / "runs.csv"))
      throw InputError(dir, "holds no cell " + plan.cell.folder + " (not a shard of this sweep?)");
    folders.push_back(folder);
  }
  MergedWorld merged = MergeWorld(plan.world.name, folders, /*partial=*/false);
  const Experiment now{"this command", WorldAsRunBy(plan.world, plan.planners), DynavVersion(), DynavCommit()};
  RequireSameExperiment({folders.front().string(), merged.world, DynavVersion(), DynavCommit()}, now,
                        {false, false, "sweep --merge joins the shards of this sweep only"});
  const size_t expected = static_cast<size_t>(plan.world.runs) * plan.planners.size();
  if (merged.records.size() != expected)
    throw InputError(folders.front().string(), "the shards hold " + std::to_string(merged.records.size()) +
                                                   " rows of this cell, not " + std::to_string(expected) +
                                                   " (a shard folder missing?)");
  *sources = std::move(merged.sources);
  return std::move(merged.records);
}

std::string PlotTitle(const WorldDef& world) {
  return world.name + ", " + std::to_string(world.runs) + " runs per cell";
}

int SweepCommand(const Args& args) {
  ArgParser parser("sweep WORLD.yaml --vary KEY=VALUES [--vary ...] [options]",
                   "Runs a grid of worlds: WORLD.yaml with each combination of the --vary values\n"
                   "(KEY a dotted world key such as obstacles.count, VALUES V1,V2,... or FROM:TO:STEP).\n"
                   "Every cell is checked like a world file before any run, keeps the world's seed\n"
                   "(paired runs across planners and cells) and is written as DIR/cells/KEY=V/ like\n"
                   "`dynav run`; DIR/sweep.csv has one row per cell and planner, DIR/sweep_runs.csv\n"
                   "every run, DIR/plots/ the crash-rate plots (PNG, SVG) and DIR/report.html one\n"
                   "self-contained page. --shard K/N writes only the cells' shard; --merge joins\n"
                   "shards; --slurm N writes an sbatch array of N shards and its merge step.");
  SweepOptions o;
  parser.AddRepeatedString("--vary", &o.vary, "KEY=VALUES", "a world key and its values, e.g. obstacles.count=1,5,10");
  parser.AddInt("-n,--runs", &o.runs, "N", "runs per cell (default: the world's `runs`)", 1, 1000000);
  parser.AddInt("-s,--seed", &o.seed, "S", "world seed of every cell (default: the world's `seed`)", 0,
                std::numeric_limits<long long>::max());
  parser.AddString("-p,--planners", &o.planners, "A,B", "planners to run (default: all in the world)");
  parser.AddInt("-j,--jobs", &o.jobs, "J", "worker threads; the output is the same for every J", 1, 256);
  parser.AddString("-o,--out", &o.out, "DIR", "output folder");
  parser.AddString("--shard", &o.shard, "K/N", "run only the run indices i with i mod N == K-1 of every cell");
  parser.AddFlag("--resume", &o.resume, "continue an interrupted sweep of the same command in DIR");
  parser.AddFlag("--merge", &o.merge, "join shard folders (given after WORLD.yaml) into DIR instead of running");
  parser.AddInt("--slurm", &o.slurm, "N", "write DIR/sweep.sbatch (N array tasks, one shard each) and DIR/merge.sh; run nothing",
                1, 10000);
  parser.AddFlag("--no-plots", &o.no_plots, "skip the plots (sweep.csv and report.html are still written)");
  parser.AddFlag("-q,--quiet", &o.quiet, "no progress bar");
  AddPluginOption(&parser, &o.plugins);
  std::vector<std::string> positionals;
  parser.AddPositionals("WORLD.yaml", &positionals, "the world file (with --merge, then the shard folders)");
  if (!parser.Parse(args)) return kExitOk;
  LoadPlugins(o.plugins);
  if (positionals.empty()) throw InputError("dynav", "sweep needs a WORLD.yaml (see dynav sweep --help)");
  if (o.vary.empty()) throw InputError("dynav", "sweep needs at least one --vary KEY=VALUES (see dynav sweep --help)");
  o.world_path = positionals.front();
  o.shard_dirs.assign(positionals.begin() + 1, positionals.end());
  if (!o.merge && !o.shard_dirs.empty())
    throw InputError("dynav", "sweep takes one WORLD.yaml; '" + o.shard_dirs.front() +
                                  "' is another (shard folders go with --merge)");
  if (o.merge && o.shard_dirs.empty()) throw InputError("dynav", "sweep --merge needs the shard folders after WORLD.yaml");
  if (o.merge + o.resume + (o.slurm > 0) + !o.shard.empty() > 1)
    throw InputError("dynav", "--merge, --resume, --slurm and --shard exclude each other");

  std::vector<SweepAxis> axes;
  std::vector<std::string> keys;
  for (const std::string& v : o.vary) {
    axes.push_back(ParseSweepAxis(v));
    keys.push_back(axes.back().key);
  }
  // Every cell is read and checked before anything runs or is written.
  const std::vector<CellPlan> plans = PlanCells(o, axes);
  if (o.slurm > 0) return WriteSlurmScripts(o, plans.front().world.name);

  BatchOptions options;
  options.planners = SplitList(o.planners);
  options.jobs = static_cast<int>(o.jobs);
  if (!o.shard.empty()) ParseShard(o.shard, &options.shard_index, &options.shard_count);
  size_t rows = 0;
  for (const CellPlan& plan : plans) rows += static_cast<size_t>(plan.world.runs) * plan.planners.size();
  CheckOutputTarget(o.out, EstimatedFolderBytes(static_cast<int>(rows), 2));  // cells, then sweep_runs.csv
  const std::vector<ManifestSource> world_sources = WorldSources(plans.front().world);

  // Run (or merge) every cell; nothing is written until all are done, but
  // the cells' journals keep every finished row meanwhile.
  if (!o.resume) RemoveJournalFolder(o.out);  // a kill's journals, now stale
  const bool killed_here = o.resume && HasJournals(o.out);
  options.stop = InstallInterruptHandlers();
  std::vector<SweepCellResult> results;
  std::vector<std::vector<ManifestSource>> cell_sources;
  std::string stop_note;
  for (const CellPlan& plan : plans) {
    SweepCellResult result;
    result.values = plan.cell.values;
    result.paper_world = plan.paper_world;
    result.paper = plan.world.reference;
    std::vector<ManifestSource> sources = world_sources;
    if (o.merge) {
      result.records = MergeCell(plan, o.shard_dirs, &sources);
    } else {
      const Experiment now{"this command", WorldAsRunBy(plan.world, plan.planners), DynavVersion(), DynavCommit(),
                           options.shard_index, options.shard_count};
      // Each cell's finished rows go to its journal as they finish, so a
      // kill -9 or a failed write of the folder loses none of them.
      const fs::path journal_path = JournalFolder(o.out) / (plan.cell.folder + ".journal");
      const std::string fingerprint = JournalFingerprint(now.world, now.shard_index, now.shard_count);
      const EarlierRuns earlier =
          o.resume ? ReadEarlierRuns(now, plan.planners, fs::path(o.out) / "cells" / plan.cell.folder, false,
                                     journal_path, fingerprint, killed_here)
                   : EarlierRuns{};
      options.runs = plan.world.runs;
      options.skip_runs = earlier.done;
      std::unique_ptr<RunJournal> journal = StartJournal(journal_path, fingerprint, CounterNames(now.world), earlier.records, &options);
      const BatchResult batch = RunBatchWithProgress(plan.world, options, o.quiet);
      options.finished = nullptr;
      result.records = MergeRecords({earlier.records, batch.records});
      for (const std::string& f : batch.failures) {
        stop_note += "failed: " + plan.cell.folder + ": " + f + "\n";
        std::fprintf(stderr, "dynav: error: %s: %s\n", plan.cell.folder.c_str(), f.c_str());
      }
      if (batch.interrupted && stop_note.empty()) stop_note = "interrupted in cell " + plan.cell.folder + "\n";
    }
    // Summarised as runs.csv stores the runs, like the cells' summaries, so a
    // merge or a resume gives the same sweep.csv as one sweep.
    result.summary = Summarize(plan.world, AsStoredInRunsCsv(result.records));
    results.push_back(std::move(result));
    cell_sources.push_back(std::move(sources));
    if (!stop_note.empty()) break;
  }

  OutputSet set(o.out);
  const std::string command = o.merge ? "sweep --merge" : "sweep";
  for (size_t i = 0; i < results.size(); ++i) {
    const CellPlan& plan = plans[i];
    const WorldDef as_run = WorldAsRunBy(plan.world, plan.planners);
    const int shard_index = o.merge ? 1 : options.shard_index, shard_count = o.merge ? 1 : options.shard_count;
    StageWorldFolder(&set, "cells/" + plan.cell.folder + "/", as_run, plan.world.arena.map_resolved_path,
                     results[i].records, {}, WorldManifest(command, as_run, shard_index, shard_count, cell_sources[i]));
  }
  Manifest top;
  top.command = command;
  top.sources = world_sources;
  if (!stop_note.empty()) {
    set.Add(kResumeNote, "dynav sweep stopped: " + std::to_string(results.size()) + " of " +
                             std::to_string(plans.size()) + " cells begun.\n" + stop_note +
                             "Continue with the same command and --resume.\n");
    StageManifest(&set, "", top);
    set.Commit();
    RemoveJournalFolder(o.out);  // the folder holds every finished row now
    std::fprintf(stderr, "dynav: sweep stopped; finished runs saved in %s/; continue with --resume\n", o.out.c_str());
    return stop_note.find("failed: ") != std::string::npos ? kExitInternal : InterruptExitStatus();
  }
  if (options.shard_count > 1) {
    StageManifest(&set, "", top);
    set.Commit();
    RemoveJournalFolder(o.out);
    std::printf("shard %d/%d of %zu cells written to %s/; join the shards with dynav sweep ... --merge\n",
                options.shard_index, options.shard_count, plans.size(), o.out.c_str());
    return kExitOk;
  }
  set.Add("sweep.csv", FormatSweepCsv(keys, results));
  set.Add("sweep_runs.csv", FormatSweepRunsCsv(keys, results));
  std::string plot_error;
  std::vector<std::string> plots;
  if (!o.no_plots) {
    const fs::path plot_dir = fs::path(set.staging()) / "plots";
    plot_error = RunPlotScript(set.StagedPath("sweep.csv"), plot_dir.string(), PlotTitle(plans.front().world));
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(plot_dir, error))
      if (entry.path().extension() == ".png") plots.push_back(entry.path().filename().string());
    std::sort(plots.begin(), plots.end());
  }
  HtmlReport page;
  page.title = "dynav sweep: " + plans.front().world.name;
  page.markdown = FormatSweepMarkdown(plans.front().world, keys, results, plots);
  page.files = {{"sweep.csv (one row per cell and planner)", "sweep.csv"},
                {"sweep_runs.csv (every run of every cell)", "sweep_runs.csv"}};
  for (const std::string& plot : plots) {
    const std::string svg = plot.substr(0, plot.size() - 4) + ".svg";
    page.files.push_back({"plots/" + svg, "plots/" + svg});
  }
  for (const CellPlan& plan : plans)
    page.files.push_back({"cells/" + plan.cell.folder + "/runs.csv", "cells/" + plan.cell.folder + "/runs.csv"});
  const std::string staging = set.staging();
  set.Add("report.html", FormatHtmlReport(page, [&staging](const std::string& path) {
            return ReadTextFile((fs::path(staging) / path).string(), "file");
          }));
  StageManifest(&set, "", top);
  set.Commit();  // an interrupted sweep's RESUME.txt goes with the old set
  RemoveJournalFolder(o.out);

  for (size_t i = 0; i < results.size(); ++i) {
    std::printf("%-40s", plans[i].cell.folder.c_str());
    for (const PlannerSummary& p : results[i].summary.planners)
      std::printf("  %s %s %s", p.planner.c_str(), FormatFixed(p.failure_rate, 3).c_str(),
                  FormatInterval(p.failure_interval.lo, p.failure_interval.hi, 3).c_str());
    std::printf("\n");
  }
  std::printf("written to %s/ (sweep.csv, sweep_runs.csv, plots/, report.html)\n", o.out.c_str());
  if (!plot_error.empty()) {
    std::fprintf(stderr, "dynav: plot error: %s (sweep.csv and report.html are written; rerun with --no-plots)\n",
                 plot_error.c_str());
    return kExitInternal;
  }
  return kExitOk;
}

const CommandRegistration kSweepRegistration(
    {"sweep", "run a grid of worlds varying world keys; sweep.csv, plots, report.html", SweepCommand});

}  // namespace
}  // namespace dynav::cli
