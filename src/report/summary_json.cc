// summary.json
#include <limits>

#include "dynav/report_files.h"
#include "report/json_writer.h"

namespace dynav {
namespace {

using report::JsonWriter;

void WriteInterval(JsonWriter* json, const std::string& key, const Interval& interval) {
  json->Key(key);
  json->BeginArray();
  json->Number(interval.lo);
  json->Number(interval.hi);
  json->EndArray();
}

// {"n": .., "mean": .., "sd": ..}; mean and sd are null for an empty sample.
void WriteSample(JsonWriter* json, const std::string& key, const MeanSd& sample) {
  json->Key(key);
  json->BeginObject();
  json->Key("n");
  json->Integer(sample.n);
  // An empty sample has no mean: NaN, which Number writes as null.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  json->Key("mean");
  json->Number(sample.n > 0 ? sample.mean : nan);
  json->Key("sd");
  json->Number(sample.n > 0 ? sample.sd : nan);
  json->EndObject();
}

void WritePaper(JsonWriter* json, const PaperComparison& paper) {
  json->Key("paper");
  json->BeginObject();
  json->Key("runs");
  json->Integer(paper.runs);
  json->Key("iterations");
  json->Number(paper.iterations);
  json->Key("distance");
  json->Number(paper.distance);
  json->Key("failure_rate");
  json->Number(paper.failure_rate);
  WriteInterval(json, "failure_rate_wilson95", paper.failure_interval);
  json->Key("ours_inside");
  json->Bool(paper.failure_rate_inside);
  json->EndObject();
}

void WritePlanner(JsonWriter* json, const PlannerSummary& p) {
  json->BeginObject();
  json->Key("planner");
  json->String(p.planner);
  json->Key("runs");
  json->Integer(p.runs);
  json->Key("reached");
  json->Integer(p.reached);
  json->Key("crashed");
  json->Integer(p.crashed);
  json->Key("timeouts");
  json->Integer(p.timeouts);
  json->Key("failure_rate");
  json->Number(p.failure_rate);
  WriteInterval(json, "failure_rate_wilson95", p.failure_interval);
  WriteSample(json, "iterations_all", p.iterations_all);
  WriteSample(json, "distance_all", p.distance_all);
  WriteSample(json, "iterations_reached", p.iterations_reached);
  WriteSample(json, "distance_reached", p.distance_reached);
  WriteSample(json, "min_clearance", p.min_clearance);
  json->Key("mean_repulsion_ticks");
  json->Number(p.mean_repulsion_ticks);
  WriteSample(json, "spl", p.spl);
  WriteSample(json, "ticks_to_goal", p.ticks_to_goal);
  if (p.has_oracle) {
    json->Key("regret");
    json->Number(p.regret);
    json->Key("unavoidable_crashes");
    json->Integer(p.unavoidable_crashes);
  }
  if (p.has_paper) WritePaper(json, p.paper);
  json->EndObject();
}

void WritePair(JsonWriter* json, const PairSummary& pair) {
  json->BeginObject();
  json->Key("first");
  json->String(pair.first);
  json->Key("second");
  json->String(pair.second);
  json->Key("paired_runs");
  json->Integer(pair.paired_runs);
  json->Key("first_only_crashed");
  json->Integer(pair.first_only_crashed);
  json->Key("second_only_crashed");
  json->Integer(pair.second_only_crashed);
  json->Key("mcnemar_exact_p");
  json->Number(pair.mcnemar_p);
  json->EndObject();
}

}  // namespace

std::string FormatSummaryJson(const WorldDef& world, const WorldSummary& summary) {
  JsonWriter json;
  json.BeginObject();
  json.Key("world");
  json.String(world.name);
  json.Key("reference_table");
  if (summary.reference_table.empty())
    json.Null();
  else
    json.String(summary.reference_table);
  json.Key("planners");
  json.BeginArray();
  for (const PlannerSummary& p : summary.planners) WritePlanner(&json, p);
  json.EndArray();
  json.Key("pairs");
  json.BeginArray();
  for (const PairSummary& pair : summary.pairs) WritePair(&json, pair);
  json.EndArray();
  json.EndObject();
  return json.Finish();
}

}  // namespace dynav
