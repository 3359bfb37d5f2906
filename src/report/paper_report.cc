#include "dynav/paper_report.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "dynav/report_files.h"

namespace dynav {
namespace {

constexpr int kPaperRuns = 20;

const PlannerSummary* FindPlanner(const WorldSummary& summary, const std::string& name) {
  for (const PlannerSummary& p : summary.planners)
    if (p.planner == name) return &p;
  return nullptr;
}

const PaperTableResult* FindTable(const std::vector<PaperTableResult>& tables, const std::string& name) {
  for (const PaperTableResult& t : tables)
    if (t.summary.reference_table == name) return &t;
  return nullptr;
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string RateWithInterval(double rate, const Interval& interval) {
  return Fixed(rate, 3) + " [" + Fixed(interval.lo, 3) + ", " + Fixed(interval.hi, 3) + "]";
}

// Adds "PLANNER in Table X below/at most PLANNER in Table Y" checks.
void Compare(const std::vector<PaperTableResult>& tables, const std::string& low_table,
             const std::string& low_planner, const std::string& high_table,
             const std::string& high_planner, bool strict, const std::string& statement,
             std::vector<OrderingCheck>* checks) {
  const PaperTableResult* low = FindTable(tables, low_table);
  const PaperTableResult* high = FindTable(tables, high_table);
  if (low == nullptr || high == nullptr) return;
  const PlannerSummary* a = FindPlanner(low->summary, low_planner);
  const PlannerSummary* b = FindPlanner(high->summary, high_planner);
  if (a == nullptr || b == nullptr) return;
  OrderingCheck check;
  check.statement = statement;
  check.holds = strict ? a->failure_rate < b->failure_rate : a->failure_rate <= b->failure_rate;
  check.detail = low_planner + " in Table " + low_table + " " + Fixed(a->failure_rate, 3) +
                 (strict ? " < " : " <= ") + high_planner + " in Table " + high_table + " " +
                 Fixed(b->failure_rate, 3);
  checks->push_back(check);
}

}  // namespace

std::vector<OrderingCheck> CheckPaperOrderings(const std::vector<PaperTableResult>& tables) {
  std::vector<OrderingCheck> checks;
  for (const char* t : {"I", "II", "III", "IV"})
    Compare(tables, t, "B", t, "A", false, std::string("B fails no more than A in Table ") + t, &checks);
  Compare(tables, "I", "B", "II", "B", true, "faster obstacles raise B's failures (II > I)", &checks);
  Compare(tables, "III", "A", "I", "A", true, "a faster robot lowers A's failures (III < I)", &checks);
  Compare(tables, "I", "A", "IV", "A", true, "ten obstacles raise A's failures (IV > I)", &checks);
  Compare(tables, "I", "B", "IV", "B", true, "ten obstacles raise B's failures (IV > I)", &checks);
  return checks;
}

int ChooseFigureRun(const std::string& table, const std::vector<RunRecord>& records) {
  std::map<int, const RunRecord*> a, b;
  for (const RunRecord& r : records) (r.planner == "A" ? a : b)[r.run] = &r;
  for (const auto& [run, ra] : a) {
    const auto found = b.find(run);
    if (found == b.end() || found->second->planner != "B") continue;
    const RunRecord& rb = *found->second;
    const bool a_crashed = ra->outcome == Outcome::kCrashed, b_crashed = rb.outcome == Outcome::kCrashed;
    const bool a_reached = ra->outcome == Outcome::kReached, b_reached = rb.outcome == Outcome::kReached;
    if ((table == "I" && a_crashed && b_reached) || ((table == "II" || table == "IV") && a_crashed && b_crashed) ||
        (table == "III" && a_reached && b_reached && rb.distance > ra->distance))
      return run;
  }
  return records.empty() ? -1 : 0;
}

std::string FormatPaperIndex(const std::vector<PaperTableResult>& tables) {
  std::string md = "# dynav: the paper's Tables I-IV reproduced\n\n";
  if (!tables.empty()) {
    md += std::to_string(tables.front().summary.planners.empty() ? 0 : tables.front().summary.planners.front().runs) +
          " paired runs per table (the paper ran 20). A failure is a crash; the paper's interval is the 95% "
          "Wilson interval of its 20-run rate, and \"inside\" says whether our rate lies in it.\n\n";
  }
  md += "## Failure rates\n\n"
        "| table | world | planner | dynav [95% Wilson] | paper | paper's interval | inside | "
        "iterations dynav / paper | distance dynav / paper | timeouts |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const PaperTableResult& t : tables) {
    for (const PlannerSummary& p : t.summary.planners) {
      md += "| " + t.summary.reference_table + " | " + t.world.name + " | " + p.planner + " | " +
            RateWithInterval(p.failure_rate, p.failure_interval) + " | ";
      if (p.has_paper) {
        md += Fixed(p.paper.failure_rate, 2) + " | [" + Fixed(p.paper.failure_interval.lo, 2) + ", " +
              Fixed(p.paper.failure_interval.hi, 2) + "] | " + (p.paper.failure_rate_inside ? "yes" : "**no**") +
              " | " + Fixed(p.iterations_all.mean, 2) + " / " + Fixed(p.paper.iterations, 2) + " | " +
              Fixed(p.distance_all.mean, 2) + " / " + Fixed(p.paper.distance, 2);
      } else {
        md += "- | - | - | " + Fixed(p.iterations_all.mean, 2) + " | " + Fixed(p.distance_all.mean, 2);
      }
      md += " | " + std::to_string(p.timeouts) + " |\n";
    }
  }
  md += "\n## Paired crash outcomes (exact McNemar, A vs B)\n\n| table | only A crashed | only B crashed | p |\n"
        "| --- | --- | --- | --- |\n";
  for (const PaperTableResult& t : tables) {
    for (const PairSummary& pair : t.summary.pairs) {
      char p_text[32];
      std::snprintf(p_text, sizeof p_text, "%.3g", pair.mcnemar_p);
      md += "| " + t.summary.reference_table + " (" + pair.first + " vs " + pair.second + ") | " +
            std::to_string(pair.first_only_crashed) + " | " + std::to_string(pair.second_only_crashed) + " | " +
            p_text + " |\n";
    }
  }
  md += "\n## The paper's orderings\n\n";
  for (const OrderingCheck& c : CheckPaperOrderings(tables))
    md += std::string("- ") + (c.holds ? "holds" : "**does not hold**") + ": " + c.statement + " (" + c.detail + ")\n";
  bool any_figure = false;
  for (const PaperTableResult& t : tables) any_figure |= !t.figure_path.empty();
  if (any_figure) {
    md += "\n## Figures (A left, B right, as the paper pairs them)\n\n";
    for (const PaperTableResult& t : tables) {
      if (t.figure_path.empty()) continue;
      md += "### Table " + t.summary.reference_table + ", run " + std::to_string(t.figure_run) + "\n\n![" +
            t.world.name + "](" + t.figure_path + ")\n\n";
      for (const std::string& gif : t.gif_paths) md += "- animation: [" + gif + "](" + gif + ")\n";
      md += "\n";
    }
  }
  md += "\nPer table: `NAME/summary.md` (all statistics), `NAME/table.md` (the first 20 runs in the "
        "paper's layout), `NAME/runs.csv` (every run).\n";
  return md;
}

std::string FormatPaperTablePage(const PaperTableResult& table) {
  std::vector<RunRecord> first;
  for (const RunRecord& r : table.records)
    if (r.run < kPaperRuns) first.push_back(r);
  const WorldSummary summary = Summarize(table.world, first);
  std::string md = "# " + table.world.name;
  if (!table.summary.reference_table.empty()) md += ": Table " + table.summary.reference_table + " of the paper";
  md += "\n\nThe first " + std::to_string(kPaperRuns) +
        " runs in the paper's layout, MEAN/AVERAGE over those runs as the paper computes it. "
        "summary.md has the statistics over all runs.\n\n";
  return md + FormatPaperStyleTable(summary, first, kPaperRuns);
}

}  // namespace dynav
