// summary.json
#include "report/report_files.h"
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
  json->Field("n", sample.n);
  json->Field("mean", report::WhenDefined(sample.n > 0, sample.mean));
  json->Field("sd", report::WhenDefined(sample.n > 0, sample.sd));
  json->EndObject();
}

void WritePaper(JsonWriter* json, const PaperComparison& paper) {
  json->Key("paper");
  json->BeginObject();
  json->Field("runs", paper.runs);
  json->Field("iterations", paper.iterations);
  json->Field("distance", paper.distance);
  json->Field("failure_rate", paper.failure_rate);
  WriteInterval(json, "failure_rate_wilson95", paper.failure_interval);
  json->Field("ours_inside", paper.failure_rate_inside);
  json->EndObject();
}

void WritePlanner(JsonWriter* json, const PlannerSummary& p) {
  json->BeginObject();
  json->Field("planner", p.planner);
  json->Field("runs", p.runs);
  json->Field("reached", p.reached);
  json->Field("crashed", p.crashed);
  json->Field("timeouts", p.timeouts);
  json->Field("invalid", p.invalid);
  json->Field("failure_rate", p.failure_rate);
  WriteInterval(json, "failure_rate_wilson95", p.failure_interval);
  WriteSample(json, "iterations_all", p.iterations_all);
  WriteSample(json, "distance_all", p.distance_all);
  WriteSample(json, "iterations_reached", p.iterations_reached);
  WriteSample(json, "distance_reached", p.distance_reached);
  WriteSample(json, "min_clearance", p.min_clearance);
  for (const auto& [counter, mean] : p.mean_counters) json->Field("mean_" + counter, mean);
  WriteSample(json, "spl", p.spl);
  WriteSample(json, "ticks_to_goal", p.ticks_to_goal);
  if (p.has_motion) {
    WriteSample(json, "mean_abs_jerk", p.mean_abs_jerk);
    WriteSample(json, "angular_effort", p.angular_effort);
  }
  if (p.has_oracle) {
    json->Field("regret", p.regret);
    json->Field("unavoidable_crashes", p.unavoidable_crashes);
  }
  if (p.has_paper) WritePaper(json, p.paper);
  json->EndObject();
}

void WritePair(JsonWriter* json, const PairSummary& pair) {
  json->BeginObject();
  json->Field("first", pair.first);
  json->Field("second", pair.second);
  json->Field("paired_runs", pair.paired_runs);
  json->Field("first_only_crashed", pair.first_only_crashed);
  json->Field("second_only_crashed", pair.second_only_crashed);
  json->Field("mcnemar_exact_p", pair.mcnemar_p);
  json->EndObject();
}

}  // namespace

std::string FormatSummaryJson(const WorldDef& world, const WorldSummary& summary) {
  JsonWriter json;
  json.BeginObject();
  json.Field("world", world.name);
  json.Field("reference_table", report::WhenDefined(!summary.reference_table.empty(), summary.reference_table));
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
