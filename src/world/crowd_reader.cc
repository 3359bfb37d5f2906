// The keys of obstacles.crowd; the rules that span keys are ValidateWorld's
// (CrowdLayoutProblem), reported here at the key that set them.
#include "world/crowd_reader.h"

#include <string>

#include "world/world_keys.h"
#include "world/world_limits.h"
#include "world/yaml_message.h"

namespace dynav {
namespace {

using yaml::Mapping;
using yaml::Range;
using yaml::Value;

void ReadCrowdOrca(const Value& value, CrowdOrcaDef* orca) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kCrowdOrcaKeys);
  if (const auto v = map.Get("neighbor_dist")) orca->neighbor_dist = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("max_neighbors")) orca->max_neighbors = v->AsInt(1, kMaxCrowdNeighbors);
  if (const auto v = map.Get("time_horizon")) orca->time_horizon = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("time_horizon_obst")) orca->time_horizon_obst = v->AsDouble(Range::Positive());
}

void ReadCrowdSocialForce(const Value& value, CrowdSocialForceDef* f) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kCrowdSocialForceKeys);
  if (const auto v = map.Get("tau")) f->tau = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("V0")) f->V0 = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("sigma")) f->sigma = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("delta_t")) f->delta_t = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("U0")) f->U0 = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("R")) f->R = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("phi")) f->phi = v->AsDouble(Range::LeftOpen(0, 180));
  if (const auto v = map.Get("c")) f->c = v->AsDouble(Range::Closed(0, 1));
}

AgentSpec ReadAgent(const Value& value, double default_radius) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kAgentKeys);
  AgentSpec agent;
  agent.radius = default_radius;
  agent.start = map.Require("start").AsVec2(Range::Finite());
  agent.goal = map.Require("goal").AsVec2(Range::Finite());
  if (const auto v = map.Get("radius")) agent.radius = v->AsDouble(Range::Positive());
  return agent;
}

// A key that only one scenario, or one behaviour, reads is an error beside
// the others: nothing is silently ignored.
void RefuseKey(const Mapping& map, const char* key, bool applies, const std::string& why) {
  if (!applies && map.Has(key)) map.FailKey(key, std::string("obstacles.crowd.") + key + " " + why);
}

}  // namespace

void ReadCrowd(const Value* value, const Value& obstacles, WorldDef* world) {
  ObstaclesDef& o = world->obstacles;
  CrowdDef& crowd = o.crowd;
  if (!value) {
    // Every default is a complete crowd: a circle crossing of count agents.
    int agent = -1;
    if (const std::string problem = CrowdLayoutProblem(*world, &agent); !problem.empty())
      obstacles.Fail(problem + " (obstacles.crowd is not given: its circle-crossing default of radius " +
                     yaml::FormatNumber(crowd.radius) + " is used)");
    return;
  }
  const Mapping map = value->AsMapping();
  map.AllowOnly(kCrowdKeys);
  const Mapping parent = obstacles.AsMapping();
  if (map.Has("agents")) {
    if (map.Has("scenario")) map.FailKey("agents", "obstacles.crowd.agents and obstacles.crowd.scenario exclude "
                                                   "each other: the listed agents are the scenario");
    if (parent.Has("count"))
      parent.FailKey("count", "obstacles.count and obstacles.crowd.agents exclude each other: give the number "
                              "of agents of a scenario, or list them");
    crowd.scenario = CrowdScenario::kAgents;
  }
  if (const auto v = map.Get("scenario")) {
    crowd.scenario = static_cast<CrowdScenario>(v->AsWordIndex(kCrowdScenarios));
    if (crowd.scenario == CrowdScenario::kAgents) v->Fail("scenario agents is given by listing obstacles.crowd.agents");
  }
  const bool listed = crowd.scenario == CrowdScenario::kAgents;
  RefuseKey(map, "radius", !listed, "places a scenario's agents and has no effect beside obstacles.crowd.agents");
  RefuseKey(map, "centre", !listed, "places a scenario's agents and has no effect beside obstacles.crowd.agents");
  RefuseKey(map, "placement", crowd.scenario == CrowdScenario::kCircleCrossing,
            "applies to scenario circle-crossing only");
  RefuseKey(map, "orca", o.behaviour == ObstacleBehaviour::kOrca, "applies to obstacles.behaviour orca only");
  RefuseKey(map, "social_force", o.behaviour == ObstacleBehaviour::kSocialForce,
            "applies to obstacles.behaviour social-force only");
  if (const auto v = map.Get("placement")) crowd.placement = static_cast<CrowdPlacement>(v->AsWordIndex(kCrowdPlacements));
  if (const auto v = map.Get("radius")) crowd.radius = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("centre")) {
    crowd.centre = v->AsVec2(Range::Finite());
    crowd.has_centre = true;
  }
  if (const auto v = map.Get("preferred_speed")) {
    crowd.preferred_speed = v->AsDouble(Range::Positive());
    if (crowd.preferred_speed > o.max_speed)
      v->Fail("the preferred speed " + yaml::FormatNumber(crowd.preferred_speed) + " exceeds obstacles.max_speed " +
              yaml::FormatNumber(o.max_speed) + ", the agents' speed limit");
  } else if (crowd.preferred_speed > o.max_speed) {
    (parent.Get("max_speed") ? *parent.Get("max_speed") : *value)
        .Fail("obstacles.max_speed " + yaml::FormatNumber(o.max_speed) + " is below the crowd's preferred_speed " +
              yaml::FormatNumber(crowd.preferred_speed) + " (its default): give obstacles.crowd.preferred_speed");
  }
  if (const auto v = map.Get("arrival_distance")) crowd.arrival_distance = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("on_arrival")) crowd.on_arrival = static_cast<ArrivalRule>(v->AsWordIndex(kArrivalRules));
  if (const auto v = map.Get("sees_robot")) crowd.sees_robot = v->AsChoice<bool>({{"false", false}, {"true", true}});
  if (const auto v = map.Get("personal_distance")) crowd.personal_distance = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("orca")) ReadCrowdOrca(*v, &crowd.orca);
  if (const auto v = map.Get("social_force")) ReadCrowdSocialForce(*v, &crowd.social_force);
  std::vector<Value> items;
  if (const auto list = map.Get("agents")) {
    items = list->AsSequence();
    if (items.size() > kMaxListedObstacles)
      list->Fail("lists " + std::to_string(items.size()) + " agents, at most " + std::to_string(kMaxListedObstacles) +
                 " are allowed");
    for (const Value& item : items) crowd.agents.push_back(ReadAgent(item, o.radius));
  }
  int agent = -1;
  if (const std::string problem = CrowdLayoutProblem(*world, &agent); !problem.empty()) {
    if (agent >= 0) items[static_cast<size_t>(agent)].Fail(problem);
    const auto at = map.Get("radius") ? map.Get("radius") : map.Get("centre");
    (at ? *at : *value).Fail(problem);
  }
}

}  // namespace dynav
