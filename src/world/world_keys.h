// The keys of each map of a world file, one list per map in the order
// docs/WORLD_FORMAT.md's tables give them. The loader allows exactly these
// (a planner's type adds its own, planner_registry.h), and
// tests/world_format_doc_test.cc checks the page's tables against them.
#pragma once

#include <string>
#include <vector>

#include "dynav/kinematics.h"

namespace dynav {

inline const std::vector<std::string> kTopLevelKeys = {"name",  "seed",    "runs",      "max_ticks",
                                                       "arena", "robot",   "obstacles", "physics",
                                                       "planners", "reference", "plugins"};
inline const std::vector<std::string> kArenaKeys = {"width", "height", "map"};
inline const std::vector<std::string> kRobotKeys = {"start",     "goal",      "max_speed", "radius",
                                                    "goal_tolerance", "sensor", "model", "max_accel",
                                                    "max_omega", "max_alpha", "heading"};
// The values of robot.model, in RobotModel's order (RobotModelName's
// spellings), and the keys only some models read (errors beside another
// model).
inline const std::vector<std::string> kRobotModels = {RobotModelName(RobotModel::kGrid),
                                                      RobotModelName(RobotModel::kHolonomic),
                                                      RobotModelName(RobotModel::kUnicycle)};
inline const std::vector<std::string> kContinuousRobotKeys = {"max_accel"};
inline const std::vector<std::string> kUnicycleRobotKeys = {"max_omega", "max_alpha", "heading"};
inline const std::vector<std::string> kSensorKeys = {"type",  "radius", "range",   "fov",
                                                     "beams", "noise",  "dropout", "latency"};
// Keys of robot.sensor that only some types read: errors beside another
// type. A lidar's range is `range`, the other types' `radius`.
inline const std::vector<std::string> kFovSensorKeys = {"fov"};      // fov, lidar
inline const std::vector<std::string> kLidarSensorKeys = {"range", "beams"};
inline const std::vector<std::string> kSensorNoiseKeys = {"position", "velocity"};
// The values of robot.sensor.type, in SensorType's order.
inline const std::vector<std::string> kSensorTypes = {"disk", "fov", "lidar"};
inline const std::vector<std::string> kObstaclesKeys = {"count", "radius", "max_speed", "speed", "spawn_clearance",
                                                        "list",  "behaviour", "crowd"};
// The values of obstacles.behaviour, in ObstacleBehaviour's order.
inline const std::vector<std::string> kObstacleBehaviours = {"ballistic", "orca", "social-force"};
// obstacles.crowd (behaviour orca or social-force), its agents and models.
inline const std::vector<std::string> kCrowdKeys = {"scenario",   "placement",  "radius",       "centre",
                                                    "preferred_speed", "arrival_distance", "on_arrival",
                                                    "sees_robot", "personal_distance", "agents",     "orca",         "social_force"};
// The values of crowd.scenario, crowd.placement, crowd.on_arrival, in their enums' order.
inline const std::vector<std::string> kCrowdScenarios = {"circle-crossing", "square-crossing", "agents"};
inline const std::vector<std::string> kCrowdPlacements = {"even", "random"};
inline const std::vector<std::string> kArrivalRules = {"stop", "new-goal"};
inline const std::vector<std::string> kAgentKeys = {"start", "goal", "radius"};
inline const std::vector<std::string> kCrowdOrcaKeys = {"neighbor_dist", "max_neighbors", "time_horizon",
                                                        "time_horizon_obst"};
inline const std::vector<std::string> kCrowdSocialForceKeys = {"tau", "V0", "sigma", "delta_t",
                                                               "U0",  "R",  "phi",   "c"};
// Keys of obstacles that only random obstacles read: errors beside `list`.
inline const std::vector<std::string> kRandomObstacleKeys = {"max_speed", "speed", "spawn_clearance"};
inline const std::vector<std::string> kListedObstacleKeys = {"position", "velocity", "radius"};
inline const std::vector<std::string> kPhysicsKeys = {"substeps"};
// The keys every planner has; the rest belong to its type's registration.
inline const std::vector<std::string> kCommonPlannerKeys = {"type", "safety_margin", "sensing_radius"};
// reference: `table`, then one row per planner name.
inline const std::vector<std::string> kReferenceKeys = {"table"};
inline const std::vector<std::string> kReferenceRowKeys = {"iterations", "distance", "failure_rate", "runs"};
// The values of reference.table: the paper's tables.
inline const std::vector<std::string> kPaperTables = {"I", "II", "III", "IV"};

}  // namespace dynav
