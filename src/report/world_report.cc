#include "report/report_files.h"

namespace dynav {

std::vector<NamedFile> FormatWorldReport(const WorldDef& world,
                                         const std::vector<RunRecord>& records) {
  const std::string runs_csv = FormatRunsCsv(records);
  // Summarize what runs.csv holds (floats at 10 digits), not the exact
  // doubles, so that a merge, which only has runs.csv, writes the same bytes.
  const std::vector<RunRecord> stored = AsStoredInRunsCsv(records);
  const WorldSummary summary = Summarize(world, stored);
  return {{"runs.csv", runs_csv},
          {"timings.csv", FormatTimingsCsv(records)},
          {"summary.md", FormatSummaryMarkdown(world, summary, stored)},
          {"summary.json", FormatSummaryJson(world, summary)}};
}

}  // namespace dynav
