// WorldDef -> world file text. The schema is the loader's (world_loader.cc);
// world_writer_test.cc reads every shipped world, writes it and reads it back.
#include "dynav/world_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "base/number_format.h"
#include "dynav/planner_registry.h"
#include "world/world_keys.h"

namespace dynav {
namespace {

// Shortest text that strtod reads back to the same double.
std::string Number(double x) { return FormatShortest(x); }

// A YAML double-quoted scalar; control characters escaped, so that a line
// break inside a value survives (YAML would fold it to a space).
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", u);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Pair(double x, double y) { return "[" + Number(x) + ", " + Number(y) + "]"; }
std::string CellPair(Cell c) { return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]"; }

class FieldList {
 public:
  void Add(std::vector<std::string> path, std::string value) {
    fields_.push_back({std::move(path), std::move(value), false});
  }
  void AddItem(std::vector<std::string> path, std::string value) {
    fields_.push_back({std::move(path), std::move(value), true});
  }
  std::vector<WorldField> Take() { return std::move(fields_); }

 private:
  std::vector<WorldField> fields_;
};

// A crowd's keys, defaults spelled out. A ballistic world writes no
// behaviour at all, so the paper worlds' world.yaml is what it always was.
void AddCrowd(const ObstaclesDef& o, FieldList* f) {
  const CrowdDef& c = o.crowd;
  f->Add({"obstacles", "behaviour"}, kObstacleBehaviours.at(static_cast<size_t>(o.behaviour)));
  const std::vector<std::string> at = {"obstacles", "crowd"};
  auto add = [&](const std::string& key, std::string value) {
    std::vector<std::string> path = at;
    path.push_back(key);
    f->Add(std::move(path), std::move(value));
  };
  if (c.scenario == CrowdScenario::kAgents) {
    for (size_t i = 0; i < c.agents.size(); ++i) {
      const AgentSpec& a = c.agents[i];
      f->AddItem({"obstacles", "crowd", "agents", std::to_string(i)},
                 "{start: " + Pair(a.start.x(), a.start.y()) + ", goal: " + Pair(a.goal.x(), a.goal.y()) +
                     ", radius: " + Number(a.radius) + "}");
    }
  } else {
    add("scenario", kCrowdScenarios.at(static_cast<size_t>(c.scenario)));
    if (c.scenario == CrowdScenario::kCircleCrossing)
      add("placement", kCrowdPlacements.at(static_cast<size_t>(c.placement)));
    add("radius", Number(c.radius));
    if (c.has_centre) add("centre", Pair(c.centre.x(), c.centre.y()));
  }
  add("preferred_speed", Number(c.preferred_speed));
  if (c.arrival_distance >= 0.0) add("arrival_distance", Number(c.arrival_distance));
  add("on_arrival", kArrivalRules.at(static_cast<size_t>(c.on_arrival)));
  add("sees_robot", c.sees_robot ? "true" : "false");
  add("personal_distance", Number(c.personal_distance));
  if (o.behaviour == ObstacleBehaviour::kOrca) {
    f->Add({"obstacles", "crowd", "orca", "neighbor_dist"}, Number(c.orca.neighbor_dist));
    f->Add({"obstacles", "crowd", "orca", "max_neighbors"}, std::to_string(c.orca.max_neighbors));
    f->Add({"obstacles", "crowd", "orca", "time_horizon"}, Number(c.orca.time_horizon));
    f->Add({"obstacles", "crowd", "orca", "time_horizon_obst"}, Number(c.orca.time_horizon_obst));
  } else {
    const CrowdSocialForceDef& s = c.social_force;
    const std::pair<const char*, double> values[] = {{"tau", s.tau}, {"V0", s.V0}, {"sigma", s.sigma},
                                                     {"delta_t", s.delta_t}, {"U0", s.U0}, {"R", s.R},
                                                     {"phi", s.phi}, {"c", s.c}};
    for (const auto& [key, value] : values) f->Add({"obstacles", "crowd", "social_force", key}, Number(value));
  }
}

// Writes every parameter of a planner, defaults included: world.yaml says
// what ran.
class ParamWriter : public ParamVisitor {
 public:
  ParamWriter(std::vector<std::string> at, FieldList* fields) : at_(std::move(at)), fields_(fields) {}
  void Number(const char* key, double* value, double, double, bool) override { Add(key, FormatShortest(*value)); }
  void Integer(const char* key, int* value, int, int) override { Add(key, std::to_string(*value)); }
  void Word(const char* key, int* index, const std::vector<std::string>& words) override {
    Add(key, words.at(static_cast<size_t>(*index)));
  }

 private:
  void Add(const char* key, std::string value) {
    std::vector<std::string> path = at_;
    path.push_back(key);
    fields_->Add(std::move(path), std::move(value));
  }
  std::vector<std::string> at_;
  FieldList* fields_;
};

void AddPlanner(const PlannerDef& p, FieldList* f) {
  const std::vector<std::string> at = {"planners", p.name};
  f->Add({"planners", p.name, "type"}, p.type);
  f->Add({"planners", p.name, "safety_margin"}, Number(p.sensing.safety_margin));
  f->Add({"planners", p.name, "sensing_radius"}, Number(p.sensing.sensing_radius));
  const PlannerRegistration* type = FindPlannerType(p.type);
  if (type == nullptr) return;  // an unregistered type: ValidateWorld reports it
  ParamWriter writer(at, f);
  ParamsOrDefaults(p, *type)->Visit(writer);
}

}  // namespace

std::vector<WorldField> WorldFields(const WorldDef& w) {
  FieldList f;
  f.Add({"name"}, Quoted(w.name));
  f.Add({"seed"}, std::to_string(w.seed));
  f.Add({"runs"}, std::to_string(w.runs));
  f.Add({"max_ticks"}, std::to_string(w.max_ticks));
  if (w.arena.map_path.empty()) {
    f.Add({"arena", "width"}, std::to_string(w.arena.width));
    f.Add({"arena", "height"}, std::to_string(w.arena.height));
  } else {
    f.Add({"arena", "map"}, Quoted(w.arena.map_path));
  }
  f.Add({"physics", "substeps"}, std::to_string(w.physics.substeps));
  for (size_t i = 0; i < w.plugins.size(); ++i) f.AddItem({"plugins", std::to_string(i)}, Quoted(w.plugins[i]));
  f.Add({"robot", "start"}, CellPair(w.robot.start));
  f.Add({"robot", "goal"}, CellPair(w.robot.goal));
  const KinematicsDef& k = w.robot.kinematics;
  // A grid robot's world is written as before robot.model existed.
  if (k.continuous()) {
    f.Add({"robot", "model"}, kRobotModels.at(static_cast<size_t>(k.model)));
    f.Add({"robot", "max_speed"}, Number(k.max_speed));
    f.Add({"robot", "max_accel"}, Number(k.max_accel));
  } else {
    f.Add({"robot", "max_speed"}, std::to_string(w.robot.max_speed));
  }
  if (k.model == RobotModel::kUnicycle) {
    f.Add({"robot", "max_omega"}, Number(k.max_omega));
    f.Add({"robot", "max_alpha"}, Number(k.max_alpha));
    if (!std::isnan(k.heading)) f.Add({"robot", "heading"}, Number(k.heading));
  }
  f.Add({"robot", "radius"}, Number(w.robot.radius));
  // Spelled out: the default (v_max) is what this run used.
  f.Add({"robot", "goal_tolerance"}, Number(w.robot.EffectiveGoalTolerance()));
  const SensorDef& sensor = w.robot.sensor;
  f.Add({"robot", "sensor", "type"}, kSensorTypes.at(static_cast<size_t>(sensor.type)));
  const bool lidar = sensor.type == SensorType::kLidar;
  f.Add({"robot", "sensor", lidar ? "range" : "radius"}, Number(sensor.radius));
  if (sensor.type != SensorType::kDisk) f.Add({"robot", "sensor", "fov"}, Number(sensor.fov));
  if (lidar) f.Add({"robot", "sensor", "beams"}, std::to_string(sensor.beams));
  f.Add({"robot", "sensor", "noise", "position"}, Number(sensor.noise_position));
  f.Add({"robot", "sensor", "noise", "velocity"}, Number(sensor.noise_velocity));
  f.Add({"robot", "sensor", "dropout"}, Number(sensor.dropout));
  f.Add({"robot", "sensor", "latency"}, std::to_string(sensor.latency));
  const ObstaclesDef& o = w.obstacles;
  f.Add({"obstacles", "radius"}, Number(o.radius));
  // The random obstacles' keys are errors beside a list (world_keys.h).
  if (!o.has_list) {
    // A crowd's speeds are its agents' (no `speed`); listed agents have no count.
    if (!o.IsCrowd() || o.crowd.scenario != CrowdScenario::kAgents)
      f.Add({"obstacles", "count"}, std::to_string(o.count));
    f.Add({"obstacles", "max_speed"}, Number(o.max_speed));
    if (!o.IsCrowd()) f.Add({"obstacles", "speed"}, o.speed == SpeedMode::kUniform ? "uniform" : "fixed");
    f.Add({"obstacles", "spawn_clearance"}, Number(o.spawn_clearance));
  } else {
    for (size_t i = 0; i < o.list.size(); ++i) {
      const ObstacleSpec& s = o.list[i];
      f.AddItem({"obstacles", "list", std::to_string(i)},
                "{position: " + Pair(s.position.x(), s.position.y()) +
                    ", velocity: " + Pair(s.velocity.x(), s.velocity.y()) + ", radius: " + Number(s.radius) + "}");
    }
  }
  if (o.IsCrowd()) AddCrowd(o, &f);
  for (const PlannerDef& p : w.planners) AddPlanner(p, &f);
  if (!w.reference.table.empty()) {
    f.Add({"reference", "table"}, Quoted(w.reference.table));
    for (const ReferenceRow& r : w.reference.rows) {
      f.Add({"reference", r.planner, "iterations"}, Number(r.iterations));
      f.Add({"reference", r.planner, "distance"}, Number(r.distance));
      f.Add({"reference", r.planner, "failure_rate"}, Number(r.failure_rate));
      f.Add({"reference", r.planner, "runs"}, std::to_string(r.runs));
    }
  }
  return f.Take();
}

std::string FieldName(const WorldField& field) {
  std::string name;
  for (const std::string& part : field.path) {
    if (field.sequence_item && &part == &field.path.back()) {
      name += "[" + part + "]";
    } else {
      name += (name.empty() ? "" : ".") + part;
    }
  }
  return name;
}

std::string FormatWorldYaml(const WorldDef& world) {
  std::string out =
      "# The world as run, written by dynav: every key explicit, command-line\n"
      "# overrides applied. `dynav run` of this file repeats the runs.\n";
  std::vector<std::string> open;  // mapping keys already written
  for (const WorldField& field : WorldFields(world)) {
    const size_t keys = field.path.size() - 1;  // the last element is the key (or item index)
    size_t common = 0;
    while (common < open.size() && common < keys && open[common] == field.path[common]) ++common;
    open.resize(common);
    for (size_t depth = common; depth < keys; ++depth) {
      out += std::string(2 * depth, ' ') + field.path[depth] + ":\n";
      open.push_back(field.path[depth]);
    }
    const std::string indent(2 * keys, ' ');
    if (field.sequence_item) {
      out += indent + "- " + field.value + "\n";
    } else {
      out += indent + field.path.back() + ": " + field.value + "\n";
    }
  }
  return out;
}

FieldDifference FirstDifference(const WorldDef& a, const WorldDef& b) {
  const std::vector<WorldField> fa = WorldFields(a), fb = WorldFields(b);
  std::map<std::string, std::string> in_b;
  for (const WorldField& f : fb) in_b[FieldName(f)] = f.value;
  std::map<std::string, bool> seen;
  for (const WorldField& f : fa) {
    const std::string name = FieldName(f);
    seen[name] = true;
    const auto other = in_b.find(name);
    if (other == in_b.end()) return {name, f.value, "(none)"};
    if (other->second != f.value) return {name, f.value, other->second};
  }
  for (const WorldField& f : fb)
    if (!seen.count(FieldName(f))) return {FieldName(f), "(none)", f.value};
  if (a.arena.blocked != b.arena.blocked) return {"arena.map (its cells)", "one map", "another"};
  return {};
}

WorldDef WorldAsRun(const WorldDef& world, const std::vector<PlannerDef>& planners,
                    const std::string& map_file) {
  WorldDef run = world;
  run.planners = planners;
  std::vector<ReferenceRow> rows;
  for (const ReferenceRow& row : world.reference.rows)
    if (std::any_of(planners.begin(), planners.end(), [&](const PlannerDef& p) { return p.name == row.planner; }))
      rows.push_back(row);
  run.reference.rows = rows;
  if (!run.arena.map_path.empty()) run.arena.map_path = map_file;
  return run;
}

}  // namespace dynav
