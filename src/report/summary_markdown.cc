// summary.md
#include <algorithm>
#include <map>
#include <set>

#include "base/number_format.h"
#include "report/report_files.h"

namespace dynav {
namespace {

constexpr int kDistanceDecimals = 4;  // as the paper prints distances

std::string Row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& cell : cells) row += " " + cell + " |";
  return row + "\n";
}

// A header row and its separator.
std::string TableHead(const std::vector<std::string>& names) {
  return Row(names) + Row(std::vector<std::string>(names.size(), "---"));
}

std::string MeanPlusSd(const MeanSd& sample, int decimals) {
  if (sample.n == 0) return "n/a";
  return FormatFixed(sample.mean, decimals) + " ± " + FormatFixed(sample.sd, decimals);
}

std::string Rate(double rate, const Interval& interval) {
  return FormatFixed(rate, 4) + " " + FormatInterval(interval.lo, interval.hi, 4);
}

std::string StatisticsSection(const WorldSummary& summary) {
  std::string md = "## Statistics\n\n";
  std::vector<std::string> head = {"planner", "runs", "reached", "crashed", "timeouts", "invalid",
                                   "failure rate [95% Wilson]", "iterations, all", "distance, all",
                                   "iterations, reached", "distance, reached", "min clearance"};
  // A column per counter, "repulsion_ticks" headed "repulsion ticks".
  if (!summary.planners.empty())
    for (const auto& counter : summary.planners.front().mean_counters) {
      std::string words = counter.first;
      std::replace(words.begin(), words.end(), '_', ' ');
      head.push_back(words);
    }
  md += TableHead(head);
  for (const PlannerSummary& p : summary.planners) {
    std::vector<std::string> row = {p.planner, std::to_string(p.runs), std::to_string(p.reached),
                                    std::to_string(p.crashed), std::to_string(p.timeouts),
                                    std::to_string(p.invalid), Rate(p.failure_rate, p.failure_interval),
                                    MeanPlusSd(p.iterations_all, 2), MeanPlusSd(p.distance_all, kDistanceDecimals),
                                    MeanPlusSd(p.iterations_reached, 2),
                                    MeanPlusSd(p.distance_reached, kDistanceDecimals), MeanPlusSd(p.min_clearance, 4)};
    for (const auto& counter : p.mean_counters) row.push_back(FormatFixed(counter.second, 2));
    md += Row(row);
  }
  md +=
      "\nMeans ± sample standard deviations; \"all\" averages every run as the paper does, "
      "\"reached\" only the runs that reached the goal. Timeouts are not failures; invalid runs (the "
      "planner commanded a move outside the robot's limits) are, wherever crashes are counted.\n\n";
  return md;
}

std::string McNemarSection(const WorldSummary& summary) {
  if (summary.pairs.empty()) return "";
  std::string md = "## Paired crash outcomes (exact McNemar)\n\n";
  for (const PairSummary& pair : summary.pairs) {
    md += "- " + pair.first + " vs " + pair.second + ": " + std::to_string(pair.paired_runs) +
          " paired runs; only " + pair.first + " crashed in " +
          std::to_string(pair.first_only_crashed) + ", only " + pair.second + " in " +
          std::to_string(pair.second_only_crashed) +
          "; p = " + FormatSignificant(pair.mcnemar_p, 4) + "\n";
  }
  return md + "\n";
}

// SPL, ticks to the goal and, when the world has an oracle, regret and the
// crashes no planner could have avoided (docs/STATISTICS.md).
std::string BeyondSection(const WorldSummary& summary) {
  bool oracle = false, motion = false;
  for (const PlannerSummary& p : summary.planners) {
    oracle |= p.has_oracle;
    motion |= p.has_motion;
  }
  std::string md = "## Path efficiency and the oracle bound\n\n";
  std::vector<std::string> head = {"planner", "SPL", "ticks to goal, reached"};
  if (motion) head.insert(head.end(), {"mean abs jerk, reached", "angular effort, reached"});
  if (oracle) head.insert(head.end(), {"regret (crash rate - oracle's)", "unavoidable crashes"});
  md += TableHead(head);
  for (const PlannerSummary& p : summary.planners) {
    std::vector<std::string> row = {p.planner, MeanPlusSd(p.spl, 4), MeanPlusSd(p.ticks_to_goal, 2)};
    if (motion) row.insert(row.end(), {MeanPlusSd(p.mean_abs_jerk, 4), MeanPlusSd(p.angular_effort, 3)});
    if (oracle) {
      row.push_back(p.has_oracle ? FormatFixed(p.regret, 4) : "-");
      row.push_back(p.has_oracle ? std::to_string(p.unavoidable_crashes) + " of " + std::to_string(p.crashed) : "-");
    }
    md += Row(row);
  }
  md += "\nSPL: success weighted by the obstacle-free shortest distance over the distance taken. ";
  if (motion)
    md += "Jerk: the mean over a run's ticks of the third difference of the robot's centre (units per tick^3); "
          "angular effort: the radians it turned (docs/STATISTICS.md). ";
  if (oracle) md += "Unavoidable: crashes in runs the oracle did not finish, where no move sequence reaches the goal.";
  return md + "\n\n";
}

std::string PaperSection(const WorldSummary& summary) {
  const PlannerSummary* first = nullptr;
  for (const PlannerSummary& p : summary.planners) {
    if (p.has_paper && first == nullptr) first = &p;
  }
  if (first == nullptr) return "";
  std::string md = "## Paper vs dynav";
  if (!summary.reference_table.empty()) md += " (Table " + summary.reference_table + ")";
  md += "\n\n";
  md += TableHead({"planner", "failure rate, dynav", "failure rate, paper", "paper's 95% Wilson",
                   "inside", "iterations, dynav", "iterations, paper", "distance, dynav",
                   "distance, paper"});
  for (const PlannerSummary& p : summary.planners) {
    if (!p.has_paper) continue;
    const PaperComparison& paper = p.paper;
    md += Row({p.planner, FormatFixed(p.failure_rate, 4), FormatFixed(paper.failure_rate, 4),
               FormatInterval(paper.failure_interval.lo, paper.failure_interval.hi, 4),
               paper.failure_rate_inside ? "yes" : "no", FormatFixed(p.iterations_all.mean, 2),
               FormatTrimmed(paper.iterations, 2),
               FormatFixed(p.distance_all.mean, kDistanceDecimals),
               FormatFixed(paper.distance, kDistanceDecimals)});
  }
  return md + "\nThe interval is the paper's failure rate over its " +
         std::to_string(first->paper.runs) + " runs; \"inside\" says whether ours lies in it.\n\n";
}

}  // namespace

std::string FormatPaperStyleTable(const WorldSummary& summary, const std::vector<RunRecord>& records,
                                  int max_rows) {
  std::map<std::pair<std::string, int>, const RunRecord*> cell;
  std::set<int> runs;
  for (const RunRecord& r : records) {
    cell[{r.planner, r.run}] = &r;
    runs.insert(r.run);
  }
  std::vector<std::string> names = {"Simulation_No"};
  for (const PlannerSummary& p : summary.planners) {
    for (const char* column : {"_Iterations", "_Distance", "_Crashed"})
      names.push_back(p.planner + column);
  }
  std::string md = "## Runs (the paper's table layout)\n\n" + TableHead(names);
  int shown = 0;
  for (int run : runs) {
    if (shown++ == max_rows) break;
    std::vector<std::string> row = {std::to_string(run + 1)};
    for (const PlannerSummary& p : summary.planners) {
      const auto found = cell.find({p.planner, run});
      if (found == cell.end()) {
        row.insert(row.end(), {"-", "-", "-"});
        continue;
      }
      const RunRecord& r = *found->second;
      row.insert(row.end(),
                 {std::to_string(r.iterations), FormatFixed(r.distance, kDistanceDecimals),
                  r.outcome == Outcome::kInvalid ? "1 (invalid)" : IsFailure(r.outcome) ? "1" : "0"});
    }
    md += Row(row);
  }
  std::vector<std::string> mean_row = {"MEAN/AVERAGE"};
  for (const PlannerSummary& p : summary.planners) {
    mean_row.insert(mean_row.end(), {FormatTrimmed(p.iterations_all.mean, 4),
                                     FormatFixed(p.distance_all.mean, kDistanceDecimals),
                                     FormatTrimmed(p.failure_rate, 4)});
  }
  md += Row(mean_row);
  if (runs.size() > static_cast<size_t>(max_rows)) {
    md += "\nThe first " + std::to_string(max_rows) + " of " +
          std::to_string(runs.size()) + " runs are listed; MEAN/AVERAGE is over all " +
          std::to_string(runs.size()) + ". runs.csv has every run.\n";
  }
  return md;
}

std::string FormatSummaryMarkdown(const WorldDef& world, const WorldSummary& summary,
                                  const std::vector<RunRecord>& records) {
  std::string md = "# dynav summary: " + world.name + "\n\n";
  if (!summary.reference_table.empty())
    md += "Reproduces Table " + summary.reference_table + " of the paper.\n\n";
  md += StatisticsSection(summary) + McNemarSection(summary) + BeyondSection(summary) + PaperSection(summary) +
        FormatPaperStyleTable(summary, records, kPaperTableMaxRows);
  return md;
}

}  // namespace dynav
