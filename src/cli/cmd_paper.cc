// dynav paper: run the four paper worlds and compare with Tables I-IV.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "base/number_format.h"
#include "base/text_input.h"
#include "cli/arg_parser.h"
#include "cli/earlier_runs.h"
#include "cli/installed_data.h"
#include "cli/interrupt.h"
#include "cli/run_journal.h"
#ifdef DYNAV_HAVE_RENDER
#include "cli/run_figures.h"
#endif
#include "cli/world_outputs.h"
#include "dynav/atomic_file.h"
#include "dynav/batch.h"
#include "report/build_info.h"
#include "report/experiment_check.h"
#include "report/html_report.h"
#include "dynav/input_error.h"
#include "report/output_set.h"
#include "report/paper_report.h"
#include "report/report_files.h"
#include "dynav/world_loader.h"

namespace dynav::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPaperWorlds = "worlds/paper";
constexpr const char* kWorldsHint = " (give the folder of the paper worlds with --worlds DIR)";

// Without --worlds: worlds/paper in the current folder (a source tree), else
// the copy installed beside this dynav (PREFIX/share/dynav/worlds/paper).
std::string DefaultPaperWorlds() {
  std::error_code error;
  if (fs::is_directory(kPaperWorlds, error)) return kPaperWorlds;
  const std::string installed = InstalledDataPath(kPaperWorlds);
  if (fs::is_directory(installed, error)) return installed;
  throw InputError(kPaperWorlds, std::string("no such folder here, nor installed at ") + installed + kWorldsHint);
}

std::vector<std::string> PaperWorldFiles(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  if (error) throw InputError(folder, "cannot read the folder: " + error.message() + kWorldsHint);
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder, std::string("holds no .yaml world files") + kWorldsHint);
  return files;
}

#ifdef DYNAV_HAVE_RENDER
// Draws the chosen run of a table with A and B, side by side, and a GIF of
// each; paths in *table are relative to out.
void DrawTableFigures(const fs::path& out, int size, FrameRenderer* renderer, PaperTableResult* table) {
  table->figure_run = ChooseFigureRun(table->summary.reference_table, table->records);
  if (table->figure_run < 0 || table->world.planners.size() < 2) return;
  const fs::path folder = out / table->world.name / "figures";
  FigureOptions options;
  options.size_px = size;
  options.gif = true;
  // Every planner of the world, left to right in file order (A, B, ...).
  Image figure;
  std::string names;
  for (const PlannerDef& planner : table->world.planners) {
    const RunFigures drawn = DrawRun(table->world, planner, table->figure_run, options, renderer, folder.string());
    figure = names.empty() ? drawn.figure : SideBySide(figure, drawn.figure);
    names += (names.empty() ? "" : "-") + planner.name;
    table->gif_paths.push_back(fs::relative(drawn.gif_path, out).string());
  }
  const fs::path pair = folder / (names + "-run" + std::to_string(table->figure_run) + ".png");
  WritePng(figure, pair.string());
  table->figure_path = fs::relative(pair, out).string();
}
#endif

// The paper's per-run rows, when the worlds folder has them.
std::vector<PaperRun> ReadPaperRows(const std::string& worlds_folder) {
  const fs::path path = fs::path(worlds_folder) / "paper_runs.csv";
  if (!fs::exists(path)) return {};
  return ParsePaperRuns(ReadTextFile(path.string(), "file"), path.string());
}

int PaperCommand(const Args& args) {
  ArgParser parser("paper [--runs N] [--out DIR] [options]",
                   "Runs the four paper worlds (Tables I-IV of the paper; --worlds) with paired\n"
                   "runs of their planners (A and B, the paper's; C, predictive, and O, the oracle\n"
                   "bound, beyond it), and writes DIR/index.md (our failure rates, intervals, means\n"
                   "and McNemar p-values beside the paper's, every metric the paper publishes with\n"
                   "a p-value against its 20 rows (paper_runs.csv in the worlds folder), and its\n"
                   "orderings), DIR/summary.json (the same numbers), per table\n"
                   "DIR/NAME/{runs.csv,summary.md,summary.json,table.md}, and figures like\n"
                   "Figs. 4-7: every planner side by side for one run of each table, with a GIF\n"
                   "of each.");
  long long runs = 500, seed = -1, jobs = 0, size = 800;  // jobs 0: the core count
  std::string out = "out/paper", worlds_folder;
  bool quiet = false, no_figures = false, resume = false;
  parser.AddInt("-n,--runs", &runs, "N", "paired runs per table", 1, 1000000);
  parser.AddInt("-s,--seed", &seed, "S", "world seed for all four tables (default: each world's own)", 0,
                std::numeric_limits<long long>::max());
  parser.AddInt("-j,--jobs", &jobs, "J", "worker threads; the default is this machine's core count", 1, 256);
  parser.AddString("-o,--out", &out, "DIR", "output folder");
  parser.AddString("--worlds", &worlds_folder, "DIR",
                   "folder of the paper worlds (default: worlds/paper here, else the installed "
                   "PREFIX/share/dynav/worlds/paper)");
  parser.AddInt("--size", &size, "PX", "figure size in pixels", 64, 4096);
  parser.AddFlag("--no-figures", &no_figures, "skip the figures and GIFs");
  parser.AddFlag("--resume", &resume, "continue a paper that was interrupted, killed or failed to write DIR, from its journals");
  parser.AddFlag("-q,--quiet", &quiet, "no progress bar");
  if (!parser.Parse(args)) return kExitOk;
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  if (worlds_folder.empty()) worlds_folder = DefaultPaperWorlds();

  const std::vector<PaperRun> paper_rows = ReadPaperRows(worlds_folder);
  std::vector<PaperTableResult> tables;
  std::vector<std::vector<ManifestSource>> sources;  // digested as read
  for (const std::string& path : PaperWorldFiles(worlds_folder)) {
    PaperTableResult table;
    table.world = LoadWorld(path);
    table.world.runs = static_cast<int>(runs);
    if (seed >= 0) table.world.seed = static_cast<std::uint64_t>(seed);
    sources.push_back(WorldSources(table.world));
    tables.push_back(std::move(table));
  }

  size_t rows = 0;
  int figures = 0;  // per table: a figure per planner, the pair figure and a GIF
  for (const PaperTableResult& table : tables) {
    rows += static_cast<size_t>(table.world.runs) * table.world.planners.size();
    figures += static_cast<int>(table.world.planners.size()) + 2;
  }
  CheckOutputTarget(out, EstimatedFolderBytes(static_cast<int>(rows), 1) +
                             (no_figures ? 0 : EstimatedFigureBytes(figures, static_cast<int>(size))));
  // The whole folder is one output set: an interrupted or failed paper
  // leaves the earlier one as it was.
  OutputSet set(out);
  BatchOptions options;
  options.jobs = static_cast<int>(jobs);
  // Ctrl-C stops after the runs under way; the journals hold every finished
  // one, so the earlier folder stays as it was and --resume goes on.
  options.stop = InstallInterruptHandlers();
  std::vector<std::string> table_pages;
  if (!resume) RemoveJournalFolder(out);  // a kill's journals, now stale
  const bool killed_here = resume && HasJournals(out);
  for (PaperTableResult& table : tables) {
    // Each table's finished rows go to its journal as they finish, so a kill
    // or a failed write loses none; --resume reads them back.
    const WorldDef as_run = WorldAsRunBy(table.world, table.world.planners);
    const Experiment now{"this command", as_run, DynavVersion(), DynavCommit()};
    const fs::path journal_path = JournalFolder(out) / (table.world.name + ".journal");
    const std::string fingerprint = JournalFingerprint(as_run, 1, 1);
    const EarlierRuns earlier =
        resume ? ReadEarlierRuns(now, table.world.planners, fs::path(out) / table.world.name, false, journal_path,
                                 fingerprint, killed_here)
               : EarlierRuns{};
    options.runs = table.world.runs;
    options.skip_runs = earlier.done;
    std::unique_ptr<RunJournal> journal = StartJournal(journal_path, fingerprint, CounterNames(as_run), earlier.records, &options);
    BatchResult result = RunBatchWithProgress(table.world, options, quiet);
    options.finished = nullptr;
    // A table short of a run would be a different experiment: fail (exit 1).
    if (!result.failures.empty()) throw std::runtime_error(result.failures.front());
    if (result.interrupted) {
      std::fprintf(stderr, "dynav: interrupted in %s; finished runs kept in %s; continue with --resume\n",
                   table.world.name.c_str(), JournalFolder(out).string().c_str());
      return InterruptExitStatus();
    }
    // As runs.csv stores them (like the tables' summary.md), so a resumed
    // paper gives the bytes of an uninterrupted one.
    table.records = AsStoredInRunsCsv(MergeRecords({earlier.records, result.records}));
    table.summary = Summarize(table.world, table.records);
    table.metrics = ComparePaperMetrics(table.summary.reference_table, paper_rows, table.records);
    table_pages.push_back(FormatPaperTablePage(table));
    std::printf("%s", FormatSummaryText(table.world, table.summary).c_str());
  }

  std::string render_error;
#ifndef DYNAV_HAVE_RENDER
  // Built with -DDYNAV_BUILD_RENDER=OFF: the tables without figures, as
  // with --no-figures.
  no_figures = true;
#endif
  if (!no_figures) {
#ifdef DYNAV_HAVE_RENDER
    try {
      FrameRenderer renderer(static_cast<int>(size));
      for (PaperTableResult& table : tables)
        DrawTableFigures(set.staging(), static_cast<int>(size), &renderer, &table);
    } catch (const RenderError& e) {
      render_error = e.what();
    }
#endif
  }
  Manifest top;
  top.command = "paper";
  for (size_t i = 0; i < tables.size(); ++i) {
    const WorldDef& world = tables[i].world;
    const WorldDef as_run = WorldAsRunBy(world, world.planners);
    StageWorldFolder(&set, world.name + "/", as_run, world.arena.map_resolved_path, tables[i].records,
                     {{"table.md", table_pages[i]}}, WorldManifest("paper", as_run, 1, 1, sources[i]));
    top.sources.insert(top.sources.end(), sources[i].begin(), sources[i].end());
  }
  const std::string index = FormatPaperIndex(tables);
  set.Add("index.md", index);
  std::vector<std::string> world_folders;
  for (const PaperTableResult& t : tables) world_folders.push_back(t.world.name);
  const std::string staging = set.staging();
  set.Add("report.html", FormatPaperHtmlReport(index, world_folders, [&staging](const std::string& path) {
            return ReadTextFile((fs::path(staging) / path).string(), "file");
          }));
  set.Add("summary.json", FormatPaperSummaryJson(tables));
  StageManifest(&set, "", top);
  set.Commit();
  RemoveJournalFolder(out);  // the folder holds every finished row now
  if (!render_error.empty()) {
    std::fprintf(stderr, "dynav: render error: %s (the tables are written; rerun with --no-figures)\n",
                 render_error.c_str());
    return kExitInternal;
  }
  const auto [tested, consistent] = CountConsistentMetrics(tables);
  if (tested > 0) {
    std::printf("\nThe paper's published metrics: %d of %d consistent (p >= %s)\n", consistent, tested,
                FormatSignificant(kPaperConsistentP, 6).c_str());
    for (const PaperTableResult& t : tables)
      for (const PaperMetric& m : t.metrics)
        if (m.tested && m.p < kPaperConsistentP)
          std::printf("  Table %-3s %-4s %-40s paper %s dynav %s p %s\n", m.table.c_str(), m.planner.c_str(),
                      m.metric.c_str(), FormatSignificant(m.paper, 4).c_str(),
                      FormatSignificant(m.ours, 4).c_str(), FormatSignificant(m.p, 2).c_str());
  }
  std::printf("\nThe paper's orderings:\n");
  for (const OrderingCheck& c : CheckPaperOrderings(tables))
    std::printf("  %-5s %s (%s)\n", c.holds ? "holds" : "FAILS", c.statement.c_str(), c.detail.c_str());
  std::printf("\ncomparison with Tables I-IV: %s/index.md\n", out.c_str());
  return kExitOk;
}

const CommandRegistration kPaperRegistration(
    {"paper", "reproduce the paper's Tables I-IV and Figs. 4-7", PaperCommand});

}  // namespace
}  // namespace dynav::cli
