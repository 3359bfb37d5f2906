#include "report/sweep_report.h"

#include "report/report_files.h"
#include "report/statistics.h"
#include "dynav/world_writer.h"
#include "report/csv.h"
#include "base/number_format.h"

namespace dynav {
namespace {

using report::CsvField;

std::string KeyColumns(const std::vector<std::string>& keys) {
  std::string text;
  for (const std::string& key : keys) text += CsvField(key) + ",";
  return text;
}

std::string ValueColumns(const SweepCellResult& cell) {
  std::string text;
  for (const std::string& value : cell.values) text += CsvField(value) + ",";
  return text;
}

const ReferenceRow* PaperRow(const SweepCellResult& cell, const std::string& planner) {
  for (const ReferenceRow& row : cell.paper.rows)
    if (row.planner == planner) return &row;
  return nullptr;
}

std::string PaperColumns(const SweepCellResult& cell, const std::string& planner) {
  const ReferenceRow* row = PaperRow(cell, planner);
  if (row == nullptr) return cell.paper_world.empty() ? ",,,,," : CsvField(cell.paper_world) + ",,,,,";
  // The paper gives rates over its runs (20): the interval is of that count.
  const auto crashed = static_cast<std::int64_t>(row->failure_rate * row->runs + 0.5);
  const Interval interval = WilsonInterval(crashed, row->runs);
  return CsvField(cell.paper_world) + "," + CsvField(cell.paper.table) + "," + std::to_string(row->runs) + "," +
         FormatG10(row->failure_rate) + "," + FormatG10(interval.lo) + "," + FormatG10(interval.hi);
}

}  // namespace

std::string FormatSweepCsv(const std::vector<std::string>& keys, const std::vector<SweepCellResult>& cells) {
  std::string csv = KeyColumns(keys) +
                    "planner,runs,reached,crashed,timeouts,invalid,crash_rate,crash_lo,crash_hi,iterations_mean,"
                    "distance_mean,iterations_reached_mean,distance_reached_mean,spl_mean,paper_world,paper_table,"
                    "paper_runs,paper_crash_rate,paper_crash_lo,paper_crash_hi\n";
  for (const SweepCellResult& cell : cells)
    for (const PlannerSummary& p : cell.summary.planners) {
      // Means over no reached run are left empty, not 0.
      const auto mean = [](const MeanSd& m) { return m.n > 0 ? FormatG10(m.mean) : std::string(); };
      csv += ValueColumns(cell) + CsvField(p.planner) + "," + std::to_string(p.runs) + "," +
             std::to_string(p.reached) + "," + std::to_string(p.crashed) + "," + std::to_string(p.timeouts) + "," +
             std::to_string(p.invalid) + "," + FormatG10(p.failure_rate) + "," + FormatG10(p.failure_interval.lo) + "," +
             FormatG10(p.failure_interval.hi) + "," + mean(p.iterations_all) + "," + mean(p.distance_all) + "," +
             mean(p.iterations_reached) + "," + mean(p.distance_reached) + "," + mean(p.spl) + "," + PaperColumns(cell, p.planner) +
             "\n";
    }
  return csv;
}

std::string FormatSweepRunsCsv(const std::vector<std::string>& keys, const std::vector<SweepCellResult>& cells) {
  std::string csv;
  for (const SweepCellResult& cell : cells) {
    const std::string runs = FormatRunsCsv(cell.records);
    const size_t header_end = runs.find('\n') + 1;
    if (csv.empty()) csv = KeyColumns(keys) + runs.substr(0, header_end);
    const std::string prefix = ValueColumns(cell);
    for (size_t at = header_end; at < runs.size();) {
      const size_t end = runs.find('\n', at) + 1;
      csv += prefix + runs.substr(at, end - at);
      at = end;
    }
  }
  return csv;
}

bool SameWorldButRuns(const WorldDef& a, const WorldDef& b) {
  WorldDef like_a = b;
  like_a.name = a.name;
  like_a.seed = a.seed;
  like_a.runs = a.runs;
  like_a.reference = a.reference;
  like_a.source_path = a.source_path;
  return FirstDifference(a, like_a).name.empty();
}

std::string FormatSweepMarkdown(const WorldDef& base, const std::vector<std::string>& keys,
                                const std::vector<SweepCellResult>& cells, const std::vector<std::string>& plots) {
  std::string over;
  for (const std::string& key : keys) over += (over.empty() ? "" : " x ") + key;
  std::string md = "# Sweep of " + base.name + " over " + over + "\n\n" + std::to_string(cells.size()) +
                   " cells, " + std::to_string(base.runs) + " paired runs per cell and planner, world seed " +
                   std::to_string(base.seed) + " in every cell (run k of every cell and planner has the seed of "
                   "(seed, k)). Crash rates with 95 % Wilson intervals; diamonds are the paper's rates with "
                   "their 20-run intervals where a cell is a paper world.\n\n## Plots\n\n";
  for (const std::string& plot : plots) md += "![" + plot + "](plots/" + plot + ")\n";
  md += "\n## Cells\n\n|";
  for (const std::string& key : keys) md += " " + key + " |";
  md += " planner | runs | crash rate | 95 % interval | iterations | distance | paper |\n|";
  for (size_t i = 0; i < keys.size() + 7; ++i) md += "---|";
  md += "\n";
  for (const SweepCellResult& cell : cells)
    for (const PlannerSummary& p : cell.summary.planners) {
      md += "|";
      for (const std::string& v : cell.values) md += " " + v + " |";
      std::string paper;
      for (const ReferenceRow& row : cell.paper.rows)
        if (row.planner == p.planner) paper = "Table " + cell.paper.table + ": " + FormatTrimmed(row.failure_rate, 3);
      md += " " + p.planner + " | " + std::to_string(p.runs) + " | " + FormatFixed(p.failure_rate, 3) +
            " | " + FormatInterval(p.failure_interval.lo, p.failure_interval.hi, 3) + " | " +
            FormatFixed(p.iterations_all.mean, 2) + " | " + FormatFixed(p.distance_all.mean, 2) +
            " | " + paper + " |\n";
    }
  return md;
}

}  // namespace dynav
