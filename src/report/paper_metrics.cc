#include "report/paper_metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "dynav/input_error.h"
#include "report/csv.h"
#include "base/random.h"

namespace dynav {
namespace {

constexpr int kPaperRunsPerTable = 20;
const char kPaperRunsHeader[] = "table,run,planner,iterations,distance,crashed";

// One run of one planner, the fields the paper prints.
struct Row {
  int iterations = 0;
  double distance = 0.0;
  bool crashed = false;
  bool reached = false;
};

// Rows of each planner, aligned: column[planner][i] is run i of every planner.
using Columns = std::map<std::string, std::vector<Row>>;
// A statistic of the runs idx of the columns; false when undefined there.
using Statistic = std::function<bool(const Columns&, const std::vector<int>& idx, double*)>;

// How many of the runs idx a metric rests on (for a reached-only mean, the
// reached runs).
using Count = std::function<int(const Columns&, const std::vector<int>& idx)>;

struct MetricDef {
  PaperMetric shown;  // table, planner, metric and key filled in
  Statistic statistic;
  Count count;
};

Count CountOf(const std::string& planner, std::function<bool(const Row&)> filter) {
  return [=](const Columns& columns, const std::vector<int>& idx) {
    int n = 0;
    for (int i : idx) n += filter(columns.at(planner)[i]);
    return n;
  };
}

// Mean of field over the runs of planner that pass filter.
Statistic MeanOf(const std::string& planner, std::function<double(const Row&)> field,
                 std::function<bool(const Row&)> filter) {
  return [=](const Columns& columns, const std::vector<int>& idx, double* out) {
    const std::vector<Row>& rows = columns.at(planner);
    double sum = 0.0;
    int n = 0;
    for (int i : idx)
      if (filter(rows[i])) sum += field(rows[i]), ++n;
    if (n == 0) return false;
    *out = sum / n;
    return true;
  };
}

bool SameRow(const Row& a, const Row& b) {
  return a.iterations == b.iterations && a.crashed == b.crashed && a.reached == b.reached &&
         std::abs(a.distance - b.distance) <= 1e-6 * std::max(1.0, std::abs(a.distance));
}

std::vector<MetricDef> Definitions(const std::string& table, const std::vector<std::string>& planners) {
  const auto iterations = [](const Row& r) { return static_cast<double>(r.iterations); };
  const auto distance = [](const Row& r) { return r.distance; };
  const auto all = [](const Row&) { return true; };
  const auto reached = [](const Row& r) { return r.reached; };
  const auto crashed = [](const Row& r) { return r.crashed; };
  std::vector<MetricDef> defs;
  const Count every = [](const Columns&, const std::vector<int>& idx) { return static_cast<int>(idx.size()); };
  const auto add = [&](const std::string& planner, const std::string& metric, const std::string& key,
                       Statistic s, Count count) {
    MetricDef d;
    d.count = std::move(count);
    d.shown.table = table;
    d.shown.planner = planner;
    d.shown.metric = metric;
    d.shown.key = key;
    d.statistic = std::move(s);
    defs.push_back(std::move(d));
  };
  for (const std::string& p : planners) {
    add(p, "crash rate", "crash_rate", MeanOf(p, [](const Row& r) { return r.crashed ? 1.0 : 0.0; }, all), every);
    add(p, "mean iterations", "iterations_all", MeanOf(p, iterations, all), every);
    add(p, "mean distance", "distance_all", MeanOf(p, distance, all), every);
    add(p, "mean iterations, reached runs", "iterations_reached", MeanOf(p, iterations, reached), CountOf(p, reached));
    add(p, "mean distance, reached runs", "distance_reached", MeanOf(p, distance, reached), CountOf(p, reached));
    add(p, "mean iterations, crashed runs", "iterations_crashed", MeanOf(p, iterations, crashed), CountOf(p, crashed));
    add(p, "mean distance, crashed runs", "distance_crashed", MeanOf(p, distance, crashed), CountOf(p, crashed));
  }
  const bool has_a = std::find(planners.begin(), planners.end(), "A") != planners.end();
  for (const std::string& p : planners) {
    if (!has_a || p == "A") continue;
    add("A/" + p, "share of runs with " + p + "'s row equal to A's", "same_as_A",
        [p](const Columns& columns, const std::vector<int>& idx, double* out) {
          const std::vector<Row>&a = columns.at("A"), &b = columns.at(p);
          int same = 0;
          for (int i : idx) same += SameRow(a[i], b[i]);
          *out = idx.empty() ? 0.0 : static_cast<double>(same) / idx.size();
          return !idx.empty();
        },
        every);
    // The paper's Table III ratios (sec. VII.C): A's means over B's.
    if (table != "III") continue;
    const auto ratio = [](Statistic numerator, Statistic denominator) -> Statistic {
      return [=](const Columns& c, const std::vector<int>& idx, double* out) {
        double n = 0.0, d = 0.0;
        if (!numerator(c, idx, &n) || !denominator(c, idx, &d) || d == 0.0) return false;
        *out = n / d;
        return true;
      };
    };
    add("A/" + p, "A's mean iterations over " + p + "'s", "ratio_iterations",
        ratio(MeanOf("A", iterations, all), MeanOf(p, iterations, all)), every);
    add("A/" + p, "A's mean distance over " + p + "'s", "ratio_distance",
        ratio(MeanOf("A", distance, all), MeanOf(p, distance, all)), every);
  }
  return defs;
}

std::vector<int> Iota(int n) {
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  return idx;
}

}  // namespace

std::vector<PaperRun> ParsePaperRuns(const std::string& text, const std::string& file_name) {
  const std::vector<std::string> header = {"table", "run", "planner", "iterations", "distance", "crashed"};
  std::vector<PaperRun> runs;
  std::set<std::tuple<std::string, std::string, int>> seen;
  int line = 1;
  for (const std::string& data : report::CsvDataLines(text, file_name, kPaperRunsHeader)) {
    ++line;
    if (data.empty()) continue;
    const report::CsvRow row(file_name, line, header, data);
    PaperRun r;
    r.table = row.Text(0);
    if (r.table != "I" && r.table != "II" && r.table != "III" && r.table != "IV")
      row.Fail(0, "expected a table I, II, III or IV");
    r.run = static_cast<int>(row.Int(1, 1, 1000000));
    r.planner = row.Text(2);
    if (r.planner.empty()) row.Fail(2, "expected a planner name");
    r.iterations = static_cast<int>(row.Int(3, 0, 1000000000));
    r.distance = row.Double(4);
    if (!(r.distance >= 0.0) || !std::isfinite(r.distance)) row.Fail(4, "expected a finite distance >= 0");
    r.crashed = row.Int(5, 0, 1) == 1;
    if (!seen.insert({r.table, r.planner, r.run}).second)
      row.Fail(1, "repeats run " + std::to_string(r.run) + " of " + r.planner + " in Table " + r.table);
    runs.push_back(r);
  }
  return runs;
}

double BinomialTwoSidedP(int k, int n, double p) {
  if (p <= 0.0) return k == 0 ? 1.0 : 0.0;
  if (p >= 1.0) return k == n ? 1.0 : 0.0;
  const auto log_pmf = [&](int i) {
    return std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
           (n - i) * std::log1p(-p);
  };
  const double observed = log_pmf(k);
  double total = 0.0;
  // Outcomes no more likely than k, with a relative tolerance for rounding.
  for (int i = 0; i <= n; ++i)
    if (log_pmf(i) <= observed + 1e-7) total += std::exp(log_pmf(i));
  return std::min(1.0, total);
}

std::vector<PaperMetric> ComparePaperMetrics(const std::string& table, const std::vector<PaperRun>& paper,
                                             const std::vector<RunRecord>& ours) {
  // The planners both sides have, in the paper's order A, B, ...
  std::map<std::string, std::map<int, Row>> paper_rows, our_rows;
  for (const PaperRun& r : paper)
    if (r.table == table) paper_rows[r.planner][r.run] = Row{r.iterations, r.distance, r.crashed, !r.crashed};
  for (const RunRecord& r : ours)
    our_rows[r.planner][r.run] = Row{r.iterations, r.distance, IsFailure(r.outcome),
                                     r.outcome == Outcome::kReached};
  std::vector<std::string> planners;
  for (const auto& [name, rows] : paper_rows)
    if (our_rows.count(name) != 0) planners.push_back(name);
  if (planners.empty()) return {};

  // Align both sides on the run indices every planner has.
  const auto align = [&](const std::map<std::string, std::map<int, Row>>& by_planner) {
    std::set<int> runs;
    for (const auto& [run, row] : by_planner.at(planners[0])) runs.insert(run);
    for (const std::string& p : planners) {
      std::set<int> kept;
      for (int run : runs)
        if (by_planner.at(p).count(run) != 0) kept.insert(run);
      runs.swap(kept);
    }
    Columns columns;
    for (const std::string& p : planners)
      for (int run : runs) columns[p].push_back(by_planner.at(p).at(run));
    return columns;
  };
  const Columns paper_columns = align(paper_rows), our_columns = align(our_rows);
  const int paper_n = static_cast<int>(paper_columns.at(planners[0]).size());
  const int our_n = static_cast<int>(our_columns.at(planners[0]).size());

  std::vector<MetricDef> defs = Definitions(table, planners);
  std::vector<PaperMetric> metrics;
  for (MetricDef& d : defs) {
    PaperMetric m = d.shown;
    m.paper_n = d.count(paper_columns, Iota(paper_n));
    m.ours_n = d.count(our_columns, Iota(our_n));
    m.paper_defined = d.statistic(paper_columns, Iota(paper_n), &m.paper);
    m.ours_defined = our_n > 0 && d.statistic(our_columns, Iota(our_n), &m.ours);
    metrics.push_back(m);
  }
  if (our_n == 0) return metrics;

  // Crash rates: exact binomial of the paper's count under our rate.
  // Everything else: 20-run samples drawn with replacement from our paired
  // runs; p = 2 min(P[T <= paper], P[T >= paper]) over the samples where T is
  // defined.
  std::vector<std::int64_t> below(defs.size(), 0), above(defs.size(), 0), defined(defs.size(), 0);
  Random random(kPaperBootstrapSeed);
  std::vector<int> idx(kPaperRunsPerTable);
  for (int r = 0; r < kPaperBootstrapReplicates; ++r) {
    for (int& i : idx) i = static_cast<int>(random.Uniform() * our_n);
    for (size_t m = 0; m < defs.size(); ++m) {
      if (!metrics[m].paper_defined || metrics[m].key == "crash_rate") continue;
      double value = 0.0;
      if (!defs[m].statistic(our_columns, idx, &value)) continue;
      const double tolerance = 1e-9 * std::max(1.0, std::abs(metrics[m].paper));
      ++defined[m];
      below[m] += value <= metrics[m].paper + tolerance;
      above[m] += value >= metrics[m].paper - tolerance;
    }
  }
  for (size_t m = 0; m < metrics.size(); ++m) {
    PaperMetric& metric = metrics[m];
    if (!metric.paper_defined || !metric.ours_defined) continue;
    if (metric.key == "crash_rate") {
      metric.tested = true;
      metric.p = BinomialTwoSidedP(static_cast<int>(std::lround(metric.paper * paper_n)), paper_n, metric.ours);
    } else if (defined[m] > 0) {
      metric.tested = true;
      metric.p = std::min(1.0, 2.0 * std::min(below[m], above[m]) / static_cast<double>(defined[m]));
    }
  }
  return metrics;
}

}  // namespace dynav
