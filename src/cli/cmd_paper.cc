// dynav paper: run the four paper worlds and compare with Tables I-IV.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/arg_parser.h"
#include "cli/run_figures.h"
#include "cli/world_outputs.h"
#include "dynav/atomic_file.h"
#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/paper_report.h"
#include "dynav/report_files.h"
#include "dynav/world_loader.h"
#include "world/text_input.h"

namespace dynav::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> PaperWorldFiles(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  if (error) throw InputError(folder, "cannot read the folder: " + error.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder, "holds no .yaml world files");
  return files;
}

// Draws the chosen run of a table with A and B, side by side, and a GIF of
// each; paths in *table are relative to out.
void DrawTableFigures(const fs::path& out, int size, FrameRenderer* renderer, PaperTableResult* table) {
  table->figure_run = ChooseFigureRun(table->summary.reference_table, table->records);
  if (table->figure_run < 0 || table->world.planners.size() < 2) return;
  const fs::path folder = out / table->world.name / "figures";
  FigureOptions options;
  options.size_px = size;
  options.gif = true;
  std::vector<Image> figures;
  for (const PlannerDef& planner : table->world.planners) {
    const RunFigures drawn = DrawRun(table->world, planner, table->figure_run, options, renderer, folder.string());
    figures.push_back(drawn.figure);
    table->gif_paths.push_back(fs::relative(drawn.gif_path, out).string());
  }
  const fs::path pair = folder / ("A-B-run" + std::to_string(table->figure_run) + ".png");
  WritePng(SideBySide(figures[0], figures[1]), pair.string());
  table->figure_path = fs::relative(pair, out).string();
}

int PaperCommand(const Args& args) {
  ArgParser parser("paper [--runs N] [--out DIR] [options]",
                   "Runs the four worlds of worlds/paper/ (Tables I-IV of the paper) with paired\n"
                   "runs of A and B, and writes DIR/index.md (our failure rates, intervals, means\n"
                   "and McNemar p-values beside the paper's, and its orderings), per table\n"
                   "DIR/NAME/{runs.csv,summary.md,summary.json,table.md}, and figures like\n"
                   "Figs. 4-7: A beside B for one run of each table, with a GIF of each.");
  long long runs = 500, seed = -1, jobs = std::max(1u, std::thread::hardware_concurrency()), size = 800;
  std::string out = "out/paper", worlds_folder = "worlds/paper";
  bool quiet = false, no_figures = false;
  parser.AddInt("-n,--runs", &runs, "N", "paired runs per table", 1, 1000000);
  parser.AddInt("-s,--seed", &seed, "S", "world seed for all four tables (default: each world's own)", 0,
                std::numeric_limits<long long>::max());
  parser.AddInt("-j,--jobs", &jobs, "J", "worker threads; the default is this machine's core count", 1, 256);
  parser.AddString("-o,--out", &out, "DIR", "output folder");
  parser.AddString("--worlds", &worlds_folder, "DIR", "folder of the paper worlds");
  parser.AddInt("--size", &size, "PX", "figure size in pixels", 64, 4096);
  parser.AddFlag("--no-figures", &no_figures, "skip the figures and GIFs");
  parser.AddFlag("-q,--quiet", &quiet, "no progress bar");
  if (!parser.Parse(args)) return kExitOk;

  std::vector<PaperTableResult> tables;
  for (const std::string& path : PaperWorldFiles(worlds_folder)) {
    PaperTableResult table;
    table.world = LoadWorld(path);
    table.world.runs = static_cast<int>(runs);
    if (seed >= 0) table.world.seed = static_cast<std::uint64_t>(seed);
    tables.push_back(std::move(table));
  }

  BatchOptions options;
  options.jobs = static_cast<int>(jobs);
  for (PaperTableResult& table : tables) {
    options.runs = table.world.runs;
    table.records = RunBatchWithProgress(table.world, options, quiet).records;
    table.summary = Summarize(table.world, table.records);
    std::vector<NamedFile> files =
        WorldFolderFiles(table.world, table.records, ReadTextFile(table.world.source_path, "file"));
    files.push_back({"table.md", FormatPaperTablePage(table)});
    WriteFilesAtomic((fs::path(out) / table.world.name).string(), files);
    std::printf("%s", FormatSummaryText(table.world, table.summary).c_str());
  }

  if (!no_figures) {
    try {
      FrameRenderer renderer(static_cast<int>(size));
      for (PaperTableResult& table : tables) DrawTableFigures(out, static_cast<int>(size), &renderer, &table);
    } catch (const RenderError& e) {
      std::fprintf(stderr, "dynav: render error: %s (the tables are written; rerun with --no-figures)\n", e.what());
      return kExitInternal;
    }
  }
  const std::string index = FormatPaperIndex(tables);
  WriteFileAtomic((fs::path(out) / "index.md").string(), index);
  std::printf("\nThe paper's orderings:\n");
  for (const OrderingCheck& c : CheckPaperOrderings(tables))
    std::printf("  %-5s %s (%s)\n", c.holds ? "holds" : "FAILS", c.statement.c_str(), c.detail.c_str());
  std::printf("\ncomparison with Tables I-IV: %s/index.md\n", out.c_str());
  return kExitOk;
}

const CommandRegistration kRegistration(
    {"paper", "reproduce the paper's Tables I-IV and Figs. 4-7", PaperCommand});

}  // namespace
}  // namespace dynav::cli
