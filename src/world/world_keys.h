// The keys of each map of a world file, one list per map in the order
// docs/WORLD_FORMAT.md's tables give them. The loader allows exactly these
// (a planner's type adds its own, planner_registry.h), and
// tests/world_format_doc_test.cc checks the page's tables against them.
#pragma once

#include <string>
#include <vector>

namespace dynav {

inline const std::vector<std::string> kTopLevelKeys = {"name",  "seed",    "runs",      "max_ticks",
                                                       "arena", "robot",   "obstacles", "physics",
                                                       "planners", "reference", "plugins"};
inline const std::vector<std::string> kArenaKeys = {"width", "height", "map"};
inline const std::vector<std::string> kRobotKeys = {"start", "goal", "max_speed", "radius", "goal_tolerance",
                                                    "sensor"};
inline const std::vector<std::string> kSensorKeys = {"type",  "radius", "range",   "fov",
                                                     "beams", "noise",  "dropout", "latency"};
// Keys of robot.sensor that only some types read: errors beside another
// type. A lidar's range is `range`, the other types' `radius`.
inline const std::vector<std::string> kFovSensorKeys = {"fov"};      // fov, lidar
inline const std::vector<std::string> kLidarSensorKeys = {"range", "beams"};
inline const std::vector<std::string> kSensorNoiseKeys = {"position", "velocity"};
// The values of robot.sensor.type, in SensorType's order.
inline const std::vector<std::string> kSensorTypes = {"disk", "fov", "lidar"};
inline const std::vector<std::string> kObstaclesKeys = {"count",           "radius", "max_speed", "speed",
                                                        "spawn_clearance", "list"};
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
