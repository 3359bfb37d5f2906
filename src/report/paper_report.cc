#include "report/paper_report.h"

#include <algorithm>
#include <map>

#include "base/number_format.h"
#include "report/report_files.h"
#include "report/find_oracle.h"
#include "report/json_writer.h"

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

std::string Fixed(double value, int decimals) { return FormatFixed(value, decimals); }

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


// A metric's value as the index shows it.
std::string MetricValue(const PaperMetric& m, double value) {
  if (m.key == "crash_rate" || m.key == "same_as_A") return Fixed(value, 3);
  if (m.key.rfind("ratio_", 0) == 0) return Fixed(100.0 * value, 1) + " %";
  return Fixed(value, 2);
}

std::string PValue(const PaperMetric& m) {
  if (!m.tested) return "-";
  if (m.p <= 0.0) return "< 1e-4";
  return FormatSignificant(m.p, 3);
}

std::string FormatMetricSection(const std::vector<PaperTableResult>& tables) {
  const auto [tested, consistent] = CountConsistentMetrics(tables);
  if (tested == 0) return "";
  std::string md =
      "\n## Every metric the paper publishes\n\n"
      "From the paper's 20 rows per table (worlds/paper/paper_runs.csv). p is two-sided: for crash rates the "
      "exact binomial chance of the paper's count under our rate, for the rest the share of " +
      std::to_string(kPaperBootstrapReplicates) +
      " samples of 20 of our paired runs (drawn with replacement, fixed seed) whose value lies as far out as the "
      "paper's, doubled. \"consistent\" is p >= " + Fixed(kPaperConsistentP, 3) + " (5 % family-wise over the "
      "tests); docs/STATISTICS.md. " + std::to_string(consistent) + " of " + std::to_string(tested) +
      " metrics are consistent.\n\n"
      "| table | planner | metric | paper (n) | dynav (n) | p | consistent |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const PaperTableResult& t : tables) {
    for (const PaperMetric& m : t.metrics) {
      md += "| " + m.table + " | " + m.planner + " | " + m.metric + " | " +
            (m.paper_defined ? MetricValue(m, m.paper) + " (" + std::to_string(m.paper_n) + ")" : "- (no such run)") +
            " | " + (m.ours_defined ? MetricValue(m, m.ours) + " (" + std::to_string(m.ours_n) + ")" : "-") + " | " +
            PValue(m) + " | " + (!m.tested ? "-" : m.p >= kPaperConsistentP ? "yes" : "**no**") + " |\n";
    }
  }
  return md;
}

std::string MeanOrDash(const MeanSd& sample, int decimals) {
  return sample.n == 0 ? "-" : Fixed(sample.mean, decimals);
}

// Planners C and O beside A and B: the metrics beyond the paper's.
std::string FormatBeyondSection(const std::vector<PaperTableResult>& tables) {
  bool any = false;
  for (const PaperTableResult& t : tables)
    for (const PlannerSummary& p : t.summary.planners) any |= p.has_oracle;
  if (!any) return "";
  std::string md =
      "\n## Beyond the paper: predictive C and the oracle bound O\n\n"
      "O searches each run's true obstacle future (the robot never moves an obstacle) over every move "
      "sequence of the robot, so a run O does not finish is unavoidable: no planner with this robot's moves "
      "reaches the goal there without contact. Regret is a planner's crash rate minus O's; \"unavoidable\" "
      "counts its crashes in such runs. SPL weighs success by the obstacle-free shortest distance over the "
      "distance taken (docs/STATISTICS.md).\n\n"
      "| table | planner | crash rate [95% Wilson] | regret | unavoidable crashes | SPL | ticks to goal | "
      "min clearance |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const PaperTableResult& t : tables) {
    for (const PlannerSummary& p : t.summary.planners) {
      std::string unavoidable = "-";
      if (p.has_oracle)
        unavoidable = std::to_string(p.unavoidable_crashes) + " of " + std::to_string(p.crashed) +
                      (p.crashed > 0 ? " (" + Fixed(100.0 * p.unavoidable_crashes / p.crashed, 1) + " %)" : "");
      md += "| " + t.summary.reference_table + " | " + p.planner + " | " +
            RateWithInterval(p.failure_rate, p.failure_interval) + " | " +
            (p.has_oracle ? Fixed(p.regret, 3) : "-") + " | " + unavoidable + " | " + MeanOrDash(p.spl, 3) +
            " | " + MeanOrDash(p.ticks_to_goal, 1) + " | " + MeanOrDash(p.min_clearance, 3) + " |\n";
    }
  }
  const OracleBoundCheck bound = CheckOracleBound(tables);
  if (bound.has_oracle) {
    md += "\nThe bound holds when O reaches the goal in every run in which another planner did: " +
          std::string(bound.violations.empty() ? "it does" : "**it does not**") + " (" +
          std::to_string(bound.runs_checked) + " runs in which some planner reached, " +
          std::to_string(bound.violations.size()) + " without O).\n";
    for (const std::string& v : bound.violations) md += "- " + v + "\n";
  }
  return md;
}

}  // namespace

OracleBoundCheck CheckOracleBound(const std::vector<PaperTableResult>& tables) {
  OracleBoundCheck check;
  for (const PaperTableResult& t : tables) {
    const PlannerDef* oracle = report::FindOracle(t.world);
    if (oracle == nullptr) continue;
    check.has_oracle = true;
    std::map<int, const RunRecord*> oracle_runs;
    std::map<int, std::string> reached_by;
    for (const RunRecord& r : t.records) {
      if (r.planner == oracle->name)
        oracle_runs[r.run] = &r;
      else if (r.outcome == Outcome::kReached)
        reached_by[r.run] += (reached_by[r.run].empty() ? "" : ", ") + r.planner;
    }
    for (const auto& [run, names] : reached_by) {
      const auto o = oracle_runs.find(run);
      if (o == oracle_runs.end()) continue;
      ++check.runs_checked;
      if (o->second->outcome != Outcome::kReached)
        check.violations.push_back("Table " + t.summary.reference_table + " run " + std::to_string(run) + ": " +
                                   names + " reached, " + oracle->name + " " + OutcomeName(o->second->outcome));
    }
  }
  return check;
}

std::pair<int, int> CountConsistentMetrics(const std::vector<PaperTableResult>& tables) {
  int tested = 0, consistent = 0;
  for (const PaperTableResult& t : tables)
    for (const PaperMetric& m : t.metrics)
      if (m.tested) ++tested, consistent += m.p >= kPaperConsistentP;
  return {tested, consistent};
}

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
  std::map<std::string, std::map<int, const RunRecord*>> by_planner;
  for (const RunRecord& r : records) by_planner[r.planner][r.run] = &r;
  const auto& a = by_planner["A"];
  const auto& b = by_planner["B"];
  for (const auto& [run, ra] : a) {
    const auto found = b.find(run);
    if (found == b.end()) continue;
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
          " paired runs per table (the paper ran 20). A failure is a crash or an invalid run (a command outside the robot's limits); the paper's interval is the 95% "
          "Wilson interval of its 20-run rate, and \"inside\" says whether our rate lies in it.\n\n";
  }
  md += "## Failure rates\n\n"
        "| table | world | planner | dynav [95% Wilson] | paper | paper's interval | inside | "
        "iterations dynav / paper | distance dynav / paper | timeouts | invalid |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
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
      md += " | " + std::to_string(p.timeouts) + " | " + std::to_string(p.invalid) + " |\n";
    }
  }
  md += FormatBeyondSection(tables);
  md += "\n## Paired crash outcomes (exact McNemar)\n\nEvery pair of planners per table; the paper's is A vs "
        "B, the question beyond it C vs B.\n\n| table | pair | only the first crashed | only the second crashed | p |\n"
        "| --- | --- | --- | --- | --- |\n";
  for (const PaperTableResult& t : tables) {
    for (const PairSummary& pair : t.summary.pairs) {
      const std::string p_text = FormatSignificant(pair.mcnemar_p, 3);
      md += "| " + t.summary.reference_table + " | " + pair.first + " vs " + pair.second + " | " +
            std::to_string(pair.first_only_crashed) + " | " + std::to_string(pair.second_only_crashed) + " | " +
            p_text + " |\n";
    }
  }
  md += FormatMetricSection(tables);
  md += "\n## The paper's orderings\n\n";
  for (const OrderingCheck& c : CheckPaperOrderings(tables))
    md += std::string("- ") + (c.holds ? "holds" : "**does not hold**") + ": " + c.statement + " (" + c.detail + ")\n";
  bool any_figure = false;
  for (const PaperTableResult& t : tables) any_figure |= !t.figure_path.empty();
  if (any_figure) {
    md += "\n## Figures (the world's planners left to right: A and B as the paper pairs them, then C and O)\n\n";
    for (const PaperTableResult& t : tables) {
      if (t.figure_path.empty()) continue;
      md += "### Table " + t.summary.reference_table + ", run " + std::to_string(t.figure_run) + "\n\n![" +
            t.world.name + "](" + t.figure_path + ")\n\n";
      for (const std::string& gif : t.gif_paths) md += "- animation: [" + gif + "](" + gif + ")\n";
      md += "\n";
    }
  }
  md += "\nPer table: `NAME/summary.md` (all statistics), `NAME/table.md` (the first 20 runs in the "
        "paper's layout), `NAME/runs.csv` (every run); `summary.json` has this page's numbers.\n";
  return md;
}

std::string FormatPaperSummaryJson(const std::vector<PaperTableResult>& tables) {
  report::JsonWriter json;
  json.BeginObject();
  const auto [tested, consistent] = CountConsistentMetrics(tables);
  json.Field("metrics_tested", tested);
  json.Field("metrics_consistent", consistent);
  json.Field("consistent_p", kPaperConsistentP);
  json.Field("bootstrap_replicates", kPaperBootstrapReplicates);
  json.Field("bootstrap_seed", static_cast<std::int64_t>(kPaperBootstrapSeed));
  json.Key("tables");
  json.BeginArray();
  for (const PaperTableResult& t : tables) {
    json.BeginObject();
    json.Field("table", t.summary.reference_table);
    json.Field("world", t.world.name);
    json.Field("runs", t.summary.planners.empty() ? 0 : t.summary.planners.front().runs);
    json.Key("planners");
    json.BeginArray();
    for (const PlannerSummary& p : t.summary.planners) {
      json.BeginObject();
      json.Field("planner", p.planner);
      json.Field("invalid", p.invalid);
      json.Field("crash_rate", p.failure_rate);
      json.Key("crash_rate_wilson95");
      json.BeginArray();
      json.Number(p.failure_interval.lo);
      json.Number(p.failure_interval.hi);
      json.EndArray();
      json.Field("spl", p.spl.mean);
      json.Field("ticks_to_goal", report::WhenDefined(p.ticks_to_goal.n > 0, p.ticks_to_goal.mean));
      json.Field("min_clearance", report::WhenDefined(p.min_clearance.n > 0, p.min_clearance.mean));
      json.Field("regret", report::WhenDefined(p.has_oracle, p.regret));
      json.Field("unavoidable_crashes", report::WhenDefined(p.has_oracle, p.unavoidable_crashes));
      json.EndObject();
    }
    json.EndArray();
    json.Key("mcnemar");
    json.BeginArray();
    for (const PairSummary& pair : t.summary.pairs) {
      json.BeginObject();
      json.Field("first", pair.first);
      json.Field("second", pair.second);
      json.Field("first_only_crashed", pair.first_only_crashed);
      json.Field("second_only_crashed", pair.second_only_crashed);
      json.Field("p", pair.mcnemar_p);
      json.EndObject();
    }
    json.EndArray();
    json.Key("metrics");
    json.BeginArray();
    for (const PaperMetric& m : t.metrics) {
      json.BeginObject();
      json.Field("planner", m.planner);
      json.Field("key", m.key);
      json.Field("metric", m.metric);
      json.Field("paper", report::WhenDefined(m.paper_defined, m.paper));
      json.Field("paper_n", m.paper_n);
      json.Field("dynav", report::WhenDefined(m.ours_defined, m.ours));
      json.Field("dynav_n", m.ours_n);
      json.Field("p", report::WhenDefined(m.tested, m.p));
      json.Field("consistent", report::WhenDefined(m.tested, m.p >= kPaperConsistentP));
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  const OracleBoundCheck bound = CheckOracleBound(tables);
  json.Key("oracle_bound");
  if (bound.has_oracle) {
    json.BeginObject();
    json.Field("runs_checked", bound.runs_checked);
    json.Key("violations");
    json.BeginArray();
    for (const std::string& v : bound.violations) json.String(v);
    json.EndArray();
    json.EndObject();
  } else {
    json.Null();
  }
  json.Key("orderings");
  json.BeginArray();
  for (const OrderingCheck& c : CheckPaperOrderings(tables)) {
    json.BeginObject();
    json.Field("statement", c.statement);
    json.Field("holds", c.holds);
    json.Field("detail", c.detail);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.Finish();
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
