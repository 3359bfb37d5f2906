#include "report/summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "report/find_oracle.h"
#include "report/report_files.h"

namespace dynav {
namespace {

// Planner names in summary order (see Summarize).
std::vector<std::string> PlannerOrder(const WorldDef& world,
                                      const std::vector<RunRecord>& records) {
  std::set<std::string> present;
  for (const RunRecord& r : records) present.insert(r.planner);
  std::vector<std::string> order;
  for (const PlannerDef& p : world.planners) {
    if (present.erase(p.name) > 0) order.push_back(p.name);
  }
  order.insert(order.end(), present.begin(), present.end());  // std::set: by name
  return order;
}

const ReferenceRow* FindReference(const WorldDef& world, const std::string& planner) {
  for (const ReferenceRow& row : world.reference.rows) {
    if (row.planner == planner) return &row;
  }
  return nullptr;
}

PaperComparison ComparePaper(const ReferenceRow& row, double our_failure_rate) {
  PaperComparison paper;
  paper.iterations = row.iterations;
  paper.distance = row.distance;
  paper.failure_rate = row.failure_rate;
  paper.runs = row.runs;
  // The paper reports rates of whole runs (10/20), so recover the count.
  const auto failures = static_cast<std::int64_t>(std::llround(row.failure_rate * row.runs));
  paper.failure_interval = WilsonInterval(failures, row.runs);
  paper.failure_rate_inside = paper.failure_interval.Contains(our_failure_rate);
  return paper;
}

// records: one planner's runs, sorted by run index.
PlannerSummary SummarizePlanner(const WorldDef& world, const std::string& planner,
                                const std::vector<const RunRecord*>& records,
                                const std::vector<std::string>& counter_columns) {
  PlannerSummary s;
  s.planner = planner;
  s.runs = static_cast<std::int64_t>(records.size());
  std::vector<double> iterations_all, distance_all, iterations_reached, distance_reached, clearance, spl,
      ticks_to_goal, jerk, effort;
  std::vector<double> counter_sums(counter_columns.size(), 0.0);
  for (const RunRecord* r : records) {
    switch (r->outcome) {
      case Outcome::kReached:
        ++s.reached;
        iterations_reached.push_back(r->iterations);
        distance_reached.push_back(r->distance);
        ticks_to_goal.push_back(r->ticks);
        if (r->has_motion) {
          jerk.push_back(r->mean_abs_jerk);
          effort.push_back(r->angular_effort);
        }
        break;
      case Outcome::kCrashed:
        ++s.crashed;
        break;
      case Outcome::kTimeout:
        ++s.timeouts;
        break;
      case Outcome::kInvalid:
        ++s.invalid;
        break;
    }
    iterations_all.push_back(r->iterations);
    distance_all.push_back(r->distance);
    if (std::isfinite(r->min_clearance)) clearance.push_back(r->min_clearance);
    for (size_t i = 0; i < counter_columns.size(); ++i)
      counter_sums[i] += static_cast<double>(CounterValue(*r, counter_columns[i]));
    spl.push_back(r->spl);
    s.has_motion = s.has_motion || r->has_motion;
  }
  const std::int64_t failures = s.crashed + s.invalid;
  s.failure_rate = s.runs > 0 ? static_cast<double>(failures) / s.runs : 0.0;
  s.failure_interval = WilsonInterval(failures, s.runs);
  s.iterations_all = DescribeSample(iterations_all);
  s.distance_all = DescribeSample(distance_all);
  s.iterations_reached = DescribeSample(iterations_reached);
  s.distance_reached = DescribeSample(distance_reached);
  s.min_clearance = DescribeSample(clearance);
  for (size_t i = 0; i < counter_columns.size(); ++i)
    s.mean_counters.emplace_back(counter_columns[i], s.runs > 0 ? counter_sums[i] / s.runs : 0.0);
  s.spl = DescribeSample(spl);
  s.ticks_to_goal = DescribeSample(ticks_to_goal);
  s.mean_abs_jerk = DescribeSample(jerk);
  s.angular_effort = DescribeSample(effort);
  if (const ReferenceRow* row = FindReference(world, planner)) {
    s.has_paper = true;
    s.paper = ComparePaper(*row, s.failure_rate);
  }
  return s;
}

using CrashByRun = std::map<int, bool>;

// Regret and unavoidable crashes of s against the oracle's runs.
void CompareWithOracle(const std::vector<const RunRecord*>& runs, const std::map<int, Outcome>& oracle,
                       PlannerSummary* s) {
  std::int64_t paired = 0, crashed = 0, oracle_crashed = 0;
  for (const RunRecord* r : runs) {
    const auto o = oracle.find(r->run);
    if (o == oracle.end()) continue;
    ++paired;
    crashed += IsFailure(r->outcome);
    oracle_crashed += IsFailure(o->second);
    if (r->outcome == Outcome::kCrashed && o->second != Outcome::kReached) ++s->unavoidable_crashes;
  }
  if (paired == 0) return;
  s->has_oracle = true;
  s->regret = static_cast<double>(crashed - oracle_crashed) / paired;
}

PairSummary SummarizePair(const std::string& first, const CrashByRun& first_crashes,
                          const std::string& second, const CrashByRun& second_crashes) {
  PairSummary pair;
  pair.first = first;
  pair.second = second;
  for (const auto& [run, first_crashed] : first_crashes) {
    const auto other = second_crashes.find(run);
    if (other == second_crashes.end()) continue;
    ++pair.paired_runs;
    if (first_crashed && !other->second) ++pair.first_only_crashed;
    if (!first_crashed && other->second) ++pair.second_only_crashed;
  }
  pair.mcnemar_p = McNemarExactP(pair.first_only_crashed, pair.second_only_crashed);
  return pair;
}

}  // namespace

WorldSummary Summarize(const WorldDef& world, const std::vector<RunRecord>& records) {
  WorldSummary summary;
  summary.world = world.name;
  summary.reference_table = world.reference.table;
  const std::vector<std::string> order = PlannerOrder(world, records);
  std::vector<std::string> counter_columns = CounterColumns(records);
  // The motion columns are summarised on their own (PlannerSummary::has_motion).
  counter_columns.erase(std::remove_if(counter_columns.begin(), counter_columns.end(), IsMotionColumn),
                        counter_columns.end());

  // Group per planner in run order so sums do not depend on record order.
  std::map<std::string, std::vector<const RunRecord*>> by_planner;
  for (const RunRecord& r : records) by_planner[r.planner].push_back(&r);
  std::map<std::string, CrashByRun> crashes;
  for (auto& [planner, runs] : by_planner) {
    std::stable_sort(runs.begin(), runs.end(),
                     [](const RunRecord* a, const RunRecord* b) { return a->run < b->run; });
    for (const RunRecord* r : runs) crashes[planner][r->run] = IsFailure(r->outcome);
  }

  const PlannerDef* oracle = report::FindOracle(world);
  std::map<int, Outcome> oracle_outcomes;
  if (oracle != nullptr)
    for (const RunRecord* r : by_planner[oracle->name]) oracle_outcomes[r->run] = r->outcome;
  for (const std::string& planner : order) {
    summary.planners.push_back(SummarizePlanner(world, planner, by_planner[planner], counter_columns));
    if (!oracle_outcomes.empty()) CompareWithOracle(by_planner[planner], oracle_outcomes, &summary.planners.back());
  }
  for (size_t i = 0; i < order.size(); ++i) {
    for (size_t j = i + 1; j < order.size(); ++j) {
      summary.pairs.push_back(
          SummarizePair(order[i], crashes[order[i]], order[j], crashes[order[j]]));
    }
  }
  return summary;
}

}  // namespace dynav
