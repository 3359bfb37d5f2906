// The console summary `dynav run` prints.
#include <tuple>

#include "base/number_format.h"
#include "report/report_files.h"

namespace dynav {

std::string FormatSummaryText(const WorldDef& world, const WorldSummary& summary) {
  std::string text = world.name;
  if (!summary.reference_table.empty()) text += " (paper Table " + summary.reference_table + ")";
  text += "\n";
  for (const PlannerSummary& p : summary.planners) {
    text += "  " + p.planner + ": " + std::to_string(p.crashed) + "/" + std::to_string(p.runs) + " crashed, ";
    // Invalid runs (outside the robot's limits) are failures too.
    if (p.invalid > 0) text += std::to_string(p.invalid) + " invalid, ";
    text += "failure " + FormatFixed(p.failure_rate, 3) + " " +
            FormatInterval(p.failure_interval.lo, p.failure_interval.hi, 3);
    if (p.has_paper) {
      text += " (paper " + FormatFixed(p.paper.failure_rate, 3) +
              (p.paper.failure_rate_inside ? ", inside its interval)" : ", OUTSIDE its interval)");
    }
    text += ", " + std::to_string(p.timeouts) + " timeouts, mean iterations " +
            FormatFixed(p.iterations_all.mean, 2) + ", distance " +
            FormatFixed(p.distance_all.mean, 4) + "\n";
  }
  for (const PairSummary& pair : summary.pairs) {
    text += "  " + pair.first + " vs " + pair.second +
            ": exact McNemar p = " + FormatSignificant(pair.mcnemar_p, 4) + " (" +
            std::to_string(pair.first_only_crashed) + " vs " +
            std::to_string(pair.second_only_crashed) + " discordant of " +
            std::to_string(pair.paired_runs) + " pairs)\n";
  }
  return text;
}

std::string FormatInvalidRunsWarning(const WorldDef& world, const std::vector<RunRecord>& records) {
  const RunRecord* first = nullptr;
  int count = 0;
  for (const RunRecord& r : records) {
    if (r.outcome != Outcome::kInvalid) continue;
    ++count;
    if (first == nullptr || std::tie(r.run, r.planner) < std::tie(first->run, first->planner)) first = &r;
  }
  if (first == nullptr) return "";
  return world.name + ": " + std::to_string(count) + (count == 1 ? " run" : " runs") +
         " ended invalid (a command outside the robot's limits); the first: " + first->message;
}

}  // namespace dynav
