// The world file schema: which keys exist, their types, defaults and ranges,
// and the checks that involve several keys (placement inside the arena,
// speeds that Box2D can represent).
#include "dynav/world_loader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/text_input.h"
#include "dynav/input_error.h"
#include "dynav/movingai.h"
#include "dynav/planner_registry.h"
#include "dynav/plugin.h"
#include "dynav/validate_world.h"
#include "world/crowd_reader.h"
#include "world/world_keys.h"
#include "world/world_limits.h"
#include "world/world_overrides.h"
#include "world/yaml_document.h"
#include "world/yaml_message.h"
#include "world/yaml_value.h"

namespace dynav {
namespace {

using yaml::Mapping;
using yaml::Range;
using yaml::Value;

constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

std::string ReadSafeName(const Value& value) {
  const std::string name = value.AsString();
  if (const std::string problem = NameProblem(name); !problem.empty()) value.Fail(yaml::Quote(name) + " " + problem);
  return name;
}

std::string ArenaText(const ArenaDef& arena) {
  return std::to_string(arena.width) + " x " + std::to_string(arena.height) + " arena" +
         (arena.map_path.empty() ? "" : " of map '" + arena.map_path + "'");
}

// "map 'm' (file column ..., row ...)": map users look cells up in the
// file, whose rows count from the top.
std::string MapCellText(Cell cell, const ArenaDef& arena) {
  return "map '" + arena.map_path + "' (file column " + std::to_string(cell.x) + ", row " +
         std::to_string(arena.height - 1 - cell.y) + ", counting from 0 at the top)";
}

std::string BlockedCellText(Cell cell, const ArenaDef& arena) {
  return yaml::CellText(cell) + " is a blocked cell of " + MapCellText(cell, arena);
}

void ReadArena(const Value& value, const std::string& world_folder, ArenaDef* arena) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kArenaKeys);
  if (const auto path = map.Get("map")) {
    for (const char* key : {"width", "height"})
      if (map.Has(key))
        map.FailKey(key, std::string("arena.") + key +
                             " cannot be given with arena.map: the map sets the arena's size");
    arena->map_path = path->AsString();
    if (arena->map_path.empty()) path->Fail("expected a map file path, got an empty string");
    const std::filesystem::path given(arena->map_path);
    arena->map_resolved_path =
        (given.is_absolute() ? given : std::filesystem::path(world_folder) / given)
            .lexically_normal()
            .string();
    // stat, not open: opening a FIFO would wait for a writer.
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(arena->map_resolved_path, error);
    if (!std::filesystem::is_regular_file(status))
      path->Fail("cannot read map file '" + arena->map_resolved_path + "': " +
                 (error                                   ? error.message()
                  : std::filesystem::is_directory(status) ? std::string("it is a folder")
                                                          : std::string("it is not a regular file")));
    // Map errors name the map file and its line, not the world file.
    MovingAiMap parsed = LoadMovingAiMap(arena->map_resolved_path);
    arena->width = parsed.width;
    arena->height = parsed.height;
    arena->blocked = std::move(parsed.arena_blocked);
    return;
  }
  if (const auto v = map.Get("width")) arena->width = v->AsInt(1, kMaxSide);
  if (const auto v = map.Get("height")) arena->height = v->AsInt(1, kMaxSide);
}

void ReadPhysics(const Value& value, PhysicsDef* physics) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kPhysicsKeys);
  if (const auto v = map.Get("substeps")) physics->substeps = v->AsInt(1, kMaxSubsteps);
}

Cell ReadCellInArena(const Value& value, const ArenaDef& arena) {
  const Cell cell = value.AsCell();
  if (!arena.Contains(cell))
    value.Fail(yaml::CellText(cell) + " lies outside the " + ArenaText(arena) + " (cells 0.." +
               std::to_string(arena.width - 1) + " x 0.." + std::to_string(arena.height - 1) + ")");
  if (arena.IsBlocked(cell)) value.Fail(BlockedCellText(cell, arena));
  return cell;
}

// Why the robot's disk on cell does not fit there, or "" when it does:
// touching the border or a blocked cell is allowed, overlapping is not.
std::string RobotDiskConflict(Cell cell, double radius, const ArenaDef& arena) {
  const Vec2 c = CellCentre(cell);
  const std::string disk = "the robot's disk of radius " + yaml::FormatNumber(radius) + " on " + yaml::CellText(cell);
  if (c.x() < radius || c.y() < radius || arena.width - c.x() < radius || arena.height - c.y() < radius)
    return disk + " reaches out of the " + ArenaText(arena) +
           " (a cell's centre is 0.5 from its sides: a robot on a border cell may touch the "
           "border, not cross it)";
  Cell blocked;
  if (arena.DiskOverlapsBlocked(c, radius, &blocked))
    return disk + " overlaps the blocked cell " + yaml::CellText(blocked) + " of " + MapCellText(blocked, arena);
  return "";
}

void ReadSensorNoise(const Value& value, SensorDef* sensor) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kSensorNoiseKeys);
  if (const auto v = map.Get("position")) sensor->noise_position = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("velocity")) sensor->noise_velocity = v->AsDouble(Range::AtLeast(0));
}

void ReadSensor(const Value& value, SensorDef* sensor) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kSensorKeys);
  if (const auto v = map.Get("type")) sensor->type = static_cast<SensorType>(v->AsWordIndex(kSensorTypes));
  const std::string type = kSensorTypes[static_cast<size_t>(sensor->type)];
  const bool lidar = sensor->type == SensorType::kLidar;
  const auto refuse = [&](const std::vector<std::string>& keys, bool applies, const std::string& types) {
    for (const std::string& key : keys)
      if (!applies && map.Has(key))
        map.FailKey(key, "robot.sensor." + key + " applies to type " + types + ", and the sensor has type " + type);
  };
  refuse(kFovSensorKeys, sensor->type != SensorType::kDisk, "fov or lidar only");
  refuse(kLidarSensorKeys, lidar, "lidar only");
  if (lidar && map.Has("radius"))
    map.FailKey("radius", "a lidar's range is robot.sensor.range, not robot.sensor.radius");
  if (const auto v = map.Get(lidar ? "range" : "radius")) sensor->radius = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("fov")) sensor->fov = v->AsDouble(Range::LeftOpen(0, 360));
  if (const auto v = map.Get("beams")) sensor->beams = v->AsInt(1, kMaxLidarBeams);
  if (const auto v = map.Get("noise")) ReadSensorNoise(*v, sensor);
  if (const auto v = map.Get("dropout")) sensor->dropout = v->AsDouble(Range::Closed(0, 1));
  if (const auto v = map.Get("latency")) sensor->latency = v->AsInt(0, kMaxSensorLatency);
}

// robot.model and the keys of its limits (a key of another model is an
// error at the key); a continuous robot's max_speed is a real number.
void ReadRobotModel(const Mapping& map, RobotDef* robot) {
  KinematicsDef& k = robot->kinematics;
  if (const auto v = map.Get("model")) k.model = static_cast<RobotModel>(v->AsWordIndex(kRobotModels));
  const std::string model = kRobotModels[static_cast<size_t>(k.model)];
  for (const std::string& key : kContinuousRobotKeys)
    if (!k.continuous() && map.Has(key))
      map.FailKey(key, "robot." + key + " applies to models holonomic and unicycle only, and robot.model is " + model);
  for (const std::string& key : kUnicycleRobotKeys)
    if (k.model != RobotModel::kUnicycle && map.Has(key))
      map.FailKey(key, "robot." + key + " applies to model unicycle only, and robot.model is " + model);
  if (!k.continuous()) {
    if (const auto v = map.Get("max_speed")) robot->max_speed = v->AsInt(1, kMaxRobotSpeed);
    return;
  }
  if (const auto v = map.Get("max_speed")) k.max_speed = v->AsDouble(Range::LeftOpen(0, kMaxRobotSpeed));
  robot->max_speed = std::max(1, static_cast<int>(std::ceil(k.max_speed - 1e-9)));
  if (const auto v = map.Get("max_accel")) k.max_accel = v->AsDouble(Range::LeftOpen(0, kMaxRobotAccel));
  if (const auto v = map.Get("max_omega")) k.max_omega = v->AsDouble(Range::LeftOpen(0, kMaxRobotOmega));
  if (const auto v = map.Get("max_alpha")) k.max_alpha = v->AsDouble(Range::LeftOpen(0, kMaxRobotAlpha));
  if (const auto v = map.Get("heading")) k.heading = v->AsDouble(Range::Closed(-kMaxRobotAlpha, kMaxRobotAlpha));
}

void ReadRobot(const Value& value, const ArenaDef& arena, RobotDef* robot) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kRobotKeys);
  if (const auto v = map.Get("radius")) robot->radius = v->AsDouble(Range::Positive());
  if (const auto v = map.Get("start")) robot->start = ReadCellInArena(*v, arena);
  if (const auto v = map.Get("goal")) robot->goal = ReadCellInArena(*v, arena);
  if (robot->start == robot->goal) {
    const Value at = map.Get("goal") ? *map.Get("goal") : value;
    at.Fail("the goal " + yaml::CellText(robot->goal) + " equals the start");
  }
  // The disk must fit at both ends; defaults that do not fit the arena at
  // all are reported by the caller.
  for (const auto& [key, cell] : {std::make_pair("start", robot->start), std::make_pair("goal", robot->goal)}) {
    if (!arena.Contains(cell) || arena.IsBlocked(cell)) continue;
    const std::string conflict = RobotDiskConflict(cell, robot->radius, arena);
    if (conflict.empty()) continue;
    const auto given = map.Get(key);
    const auto radius = map.Get("radius");
    (given ? *given : radius ? *radius : value).Fail(conflict);
  }
  ReadRobotModel(map, robot);
  if (const auto v = map.Get("goal_tolerance")) robot->goal_tolerance = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("sensor")) ReadSensor(*v, &robot->sensor);
}

// No obstacle may ever reach Box2D's clamp; refused at the key that set the
// speeds, with ValidateWorld's rule (SpeedProblem).
void CheckSpeedsForPhysics(const Value& at, const ObstaclesDef& obstacles, const PhysicsDef& physics) {
  if (const std::string problem = SpeedProblem(obstacles, physics); !problem.empty()) at.Fail(problem);
}

ObstacleSpec ReadListedObstacle(const Value& value, double default_radius) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kListedObstacleKeys);
  ObstacleSpec obstacle;
  obstacle.radius = default_radius;
  obstacle.position = map.Require("position").AsVec2(Range::Finite());
  if (const auto v = map.Get("velocity")) obstacle.velocity = v->AsVec2(Range::Finite());
  if (const auto v = map.Get("radius")) obstacle.radius = v->AsDouble(Range::Positive());
  return obstacle;
}

// Explicit obstacles must start wholly inside the arena, apart from each
// other and from the robot: Box2D would otherwise push them apart at t = 0.
void CheckListedPlacement(const std::vector<Value>& items, const WorldDef& world) {
  const ArenaDef& arena = world.arena;
  const std::vector<ObstacleSpec>& list = world.obstacles.list;
  const Vec2 start = CellCentre(world.robot.start);
  for (size_t i = 0; i < list.size(); ++i) {
    const ObstacleSpec& o = list[i];
    const double r = o.radius;
    if (o.position.x() < r || o.position.y() < r || o.position.x() > arena.width - r ||
        o.position.y() > arena.height - r)
      items[i].Fail("the disk of radius " + yaml::FormatNumber(r) + " at (" +
                    yaml::FormatNumber(o.position.x()) + ", " + yaml::FormatNumber(o.position.y()) +
                    ") does not lie inside the " + ArenaText(arena));
    if ((o.position - start).norm() < r + world.robot.radius)
      items[i].Fail("overlaps the robot at its start " + yaml::CellText(world.robot.start));
    for (size_t j = 0; j < i; ++j)
      if ((o.position - list[j].position).norm() < r + list[j].radius)
        items[i].Fail("overlaps " + items[j].path());
    Cell blocked;
    if (arena.DiskOverlapsBlocked(o.position, r, &blocked))
      items[i].Fail("the disk of radius " + yaml::FormatNumber(r) + " at (" +
                    yaml::FormatNumber(o.position.x()) + ", " + yaml::FormatNumber(o.position.y()) +
                    ") overlaps the blocked cell " + yaml::CellText(blocked) + " of " +
                    MapCellText(blocked, arena));
  }
}

void ReadObstacles(const Value& value, WorldDef* world) {
  ObstaclesDef& obstacles = world->obstacles;
  const Mapping map = value.AsMapping();
  map.AllowOnly(kObstaclesKeys);
  if (map.Has("count") && map.Has("list")) {
    // Report at whichever of the two comes second.
    const auto& entries = map.entries();
    std::string second;
    for (const auto& entry : entries)
      if (entry.key == "count" || entry.key == "list") second = entry.key;
    map.FailKey(second, "obstacles.count and obstacles.list exclude each other: give the "
                        "number of random obstacles or list them, not both");
  }
  // Nothing is silently ignored: the keys of random obstacles have no
  // effect on listed ones.
  if (map.Has("list"))
    for (const std::string& key : kRandomObstacleKeys)
      if (map.Has(key))
        map.FailKey(key, "obstacles." + key + " applies to random obstacles (count) only and has no effect "
                         "beside obstacles.list: give each listed obstacle its velocity instead");
  if (const auto v = map.Get("behaviour"))
    obstacles.behaviour = static_cast<ObstacleBehaviour>(v->AsWordIndex(kObstacleBehaviours));
  if (obstacles.IsCrowd()) {
    if (map.Has("list"))
      map.FailKey("list", "obstacles.list lists ballistic obstacles, and the behaviour is " +
                              kObstacleBehaviours[static_cast<size_t>(obstacles.behaviour)] +
                              ": list agents with their goals as obstacles.crowd.agents");
    if (map.Has("speed"))
      map.FailKey("speed", "obstacles.speed draws ballistic obstacles' speeds; agents steer at "
                           "obstacles.crowd.preferred_speed");
  } else if (map.Has("crowd")) {
    map.FailKey("crowd", "obstacles.crowd applies to obstacles.behaviour orca or social-force only, and the "
                         "behaviour is ballistic");
  }
  if (const auto v = map.Get("count")) obstacles.count = v->AsInt(0, kMaxObstacleCount);
  if (const auto v = map.Get("radius")) {
    obstacles.radius = v->AsDouble(Range::Positive());
    const ArenaDef& arena = world->arena;
    if (2 * obstacles.radius > std::min(arena.width, arena.height))
      v->Fail("a disk of radius " + yaml::FormatNumber(obstacles.radius) + " does not fit in the " +
              ArenaText(arena));
  }
  if (const auto v = map.Get("max_speed")) obstacles.max_speed = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("speed"))
    obstacles.speed = v->AsChoice<SpeedMode>({{"fixed", SpeedMode::kFixed},
                                              {"uniform", SpeedMode::kUniform}});
  if (const auto v = map.Get("spawn_clearance"))
    obstacles.spawn_clearance = v->AsDouble(Range::AtLeast(0));
  const auto list = map.Get("list");
  if (!list) {
    const auto at = map.Get("max_speed") ? map.Get("max_speed") : map.Get("count");
    CheckSpeedsForPhysics(at ? *at : value, obstacles, world->physics);
    if (obstacles.IsCrowd()) {
      const auto crowd = map.Get("crowd");
      ReadCrowd(crowd ? &*crowd : nullptr, value, world);
    }
    return;
  }
  const std::vector<Value> items = list->AsSequence();
  if (items.size() > kMaxListedObstacles)
    list->Fail("lists " + std::to_string(items.size()) + " obstacles, at most " +
               std::to_string(kMaxListedObstacles) + " are allowed (use count for more)");
  obstacles.has_list = true;
  for (const Value& item : items) obstacles.list.push_back(ReadListedObstacle(item, obstacles.radius));
  CheckListedPlacement(items, *world);
  CheckSpeedsForPhysics(*list, obstacles, world->physics);
}

// Reads the keys a planner's entry gives into its type's parameters, each
// checked at its key with the bounds the type names.
class YamlParamReader : public ParamVisitor {
 public:
  explicit YamlParamReader(const Mapping& map) : map_(map) {}
  void Number(const char* key, double* value, double min, double max, bool min_open) override {
    if (const auto v = map_.Get(key)) *value = v->AsDouble(Range{min, max, !min_open, true});
  }
  void Integer(const char* key, int* value, int min, int max) override {
    if (const auto v = map_.Get(key)) *value = v->AsInt(min, max);
  }
  void Word(const char* key, int* index, const std::vector<std::string>& words) override {
    if (const auto v = map_.Get(key)) *index = v->AsWordIndex(words);
  }

 private:
  const Mapping& map_;
};

bool ListsKey(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// A planner without sensing_radius senses with the robot's sensor's range.
PlannerDef ReadPlanner(const std::string& name, const Value& value, const SensorDef& sensor) {
  const Mapping map = value.AsMapping();
  const std::vector<const PlannerRegistration*> types = PlannerTypes();
  std::vector<std::vector<std::string>> type_keys;
  std::vector<std::string> keys = kCommonPlannerKeys;
  for (const PlannerRegistration* type : types) {
    type_keys.push_back(ParamKeys(*type));
    for (const std::string& key : type_keys.back())
      if (!ListsKey(keys, key)) keys.push_back(key);
  }
  // The type first: a plugin's type that was not loaded is named as such,
  // not as its keys.
  const Value type_value = map.Require("type");
  std::vector<std::string> type_names;
  for (const PlannerRegistration* type : types) type_names.push_back(type->type);
  const size_t chosen = static_cast<size_t>(type_value.AsWordIndex(type_names));
  map.AllowOnly(keys);
  PlannerDef planner;
  planner.name = name;
  planner.sensing.sensing_radius = sensor.radius;
  const PlannerRegistration& type = *types[chosen];
  // A key of another type: name the types it belongs to.
  for (const std::string& key : keys) {
    if (ListsKey(kCommonPlannerKeys, key) || ListsKey(type_keys[chosen], key) || !map.Has(key)) continue;
    std::string owners;
    for (size_t t = 0; t < types.size(); ++t)
      if (ListsKey(type_keys[t], key)) owners += (owners.empty() ? "" : ", ") + types[t]->type;
    map.FailKey(key, "planners." + name + "." + key + " applies to type " + owners +
                         " only, and planner " + name + " has type " + type.type);
  }
  planner.type = type.type;
  if (const auto v = map.Get("safety_margin")) planner.sensing.safety_margin = v->AsDouble(Range::AtLeast(0));
  if (const auto v = map.Get("sensing_radius")) planner.sensing.sensing_radius = v->AsDouble(Range::Positive());
  std::unique_ptr<PlannerParams> params = type.make_params();
  YamlParamReader reader(map);
  params->Visit(reader);
  planner.params = AnyPlannerParams(std::move(params));
  return planner;
}

// Loads each plugin of the list, so that the planners after it may name
// its types; a plugin's error is reported at its entry.
std::vector<std::string> ReadPlugins(const Value& value, const std::string& world_folder) {
  std::vector<std::string> resolved;
  for (const Value& item : value.AsSequence()) {
    const std::filesystem::path given(item.AsString());
    if (given.empty()) item.Fail("expected a plugin file path, got an empty string");
    const std::string path =
        (given.is_absolute() ? given : std::filesystem::path(world_folder) / given).lexically_normal().string();
    try {
      LoadPlugin(path);
    } catch (const InputError& e) {
      item.Fail(e.file() + ": " + e.message());
    }
    resolved.push_back(std::filesystem::absolute(path).lexically_normal().string());
  }
  return resolved;
}

std::vector<PlannerDef> DefaultPlanners(const SensorDef& sensor) {
  PlannerDef a;
  a.name = "A";
  a.sensing.sensing_radius = sensor.radius;
  PlannerDef b = a;
  b.name = "B";
  b.type = "astar-apf";
  return {a, b};
}

std::vector<PlannerDef> ReadPlanners(const Value& value, const SensorDef& sensor) {
  const Mapping map = value.AsMapping();
  if (map.entries().empty()) value.Fail("lists no planner");
  std::vector<PlannerDef> planners;
  for (const Mapping::Entry& entry : map.entries()) {
    if (const std::string problem = NameProblem(entry.key); !problem.empty())
      map.FailKey(entry.key, "planner name " + yaml::Quote(entry.key) + " " + problem);
    planners.push_back(ReadPlanner(entry.key, entry.value, sensor));
  }
  return planners;
}

ReferenceRow ReadReferenceRow(const std::string& planner, const Value& value) {
  const Mapping map = value.AsMapping();
  map.AllowOnly(kReferenceRowKeys);
  ReferenceRow row;
  row.planner = planner;
  row.iterations = map.Require("iterations").AsDouble(Range::AtLeast(0));
  row.distance = map.Require("distance").AsDouble(Range::AtLeast(0));
  row.failure_rate = map.Require("failure_rate").AsDouble(Range::Closed(0, 1));
  if (const auto v = map.Get("runs")) row.runs = v->AsInt(1, kMaxRuns);
  return row;
}

// Every key but `table` names one of the world's planners.
ReferenceDef ReadReference(const Value& value, const std::vector<PlannerDef>& planners) {
  const Mapping map = value.AsMapping();
  std::vector<std::string> keys = kReferenceKeys;
  for (const PlannerDef& planner : planners) keys.push_back(planner.name);
  for (const Mapping::Entry& entry : map.entries())
    if (std::find(keys.begin(), keys.end(), entry.key) == keys.end())
      map.FailKey(entry.key, "reference." + entry.key + " names no planner of this world" +
                                 " (reference holds table and rows for: " +
                                 yaml::JoinNames({keys.begin() + 1, keys.end()}) + ")");
  ReferenceDef reference;
  const Value table = map.Require("table");
  reference.table = kPaperTables[static_cast<size_t>(table.AsWordIndex(kPaperTables))];
  for (const Mapping::Entry& entry : map.entries())
    if (entry.key != "table") reference.rows.push_back(ReadReferenceRow(entry.key, entry.value));
  return reference;
}

WorldDef ReadWorld(const Mapping& root, const std::string& source) {
  root.AllowOnly(kTopLevelKeys);
  WorldDef world;
  world.source_path = source;
  if (const auto v = root.Get("name")) world.name = ReadSafeName(*v);
  if (const auto v = root.Get("seed")) world.seed = static_cast<std::uint64_t>(v->AsInteger(0, kMaxSeed));
  if (const auto v = root.Get("runs")) world.runs = v->AsInt(1, kMaxRuns);
  if (const auto v = root.Get("max_ticks")) world.max_ticks = v->AsInt(1, kMaxTicks);
  // Order matters: placement checks read the arena, speed checks the physics.
  if (const auto v = root.Get("arena"))
    ReadArena(*v, std::filesystem::path(source).parent_path().string(), &world.arena);
  if (const auto v = root.Get("physics")) ReadPhysics(*v, &world.physics);
  if (const auto v = root.Get("robot")) ReadRobot(*v, world.arena, &world.robot);
  // Given cells were checked where they stand; this catches the defaults.
  const ArenaDef& arena = world.arena;
  const RobotDef& robot = world.robot;
  if (!(arena.Contains(robot.start) && arena.Contains(robot.goal)))
    root.Fail("robot.start and robot.goal default to [1, 1] and [98, 98], which do not fit the " +
              ArenaText(arena) + "; give both");
  for (const auto& [key, cell] : {std::make_pair("start", robot.start), std::make_pair("goal", robot.goal)})
    if (arena.IsBlocked(cell))
      root.Fail(std::string("robot.") + key + " is not given and its default " +
                BlockedCellText(cell, arena) + "; give robot." + key);
  if (const auto v = root.Get("obstacles")) ReadObstacles(*v, &world);
  if (const auto v = root.Get("plugins"))
    world.plugins = ReadPlugins(*v, std::filesystem::path(source).parent_path().string());
  world.planners = root.Has("planners") ? ReadPlanners(*root.Get("planners"), world.robot.sensor)
                                         : DefaultPlanners(world.robot.sensor);
  if (world.obstacles.IsCrowd() && world.obstacles.crowd.sees_robot)
    for (const PlannerDef& p : world.planners)
      if (p.type == "oracle")
        root.Get("planners")->AsMapping().FailKey(p.name, OracleUnavailable(p.name));
  if (const auto v = root.Get("reference")) world.reference = ReadReference(*v, world.planners);
  ValidateWorld(world);  // a net: every bound was checked at its key above
  return world;
}

// Reads the parsed document of source_name.
WorldDef ReadDocument(const YAML::Node& document, const std::string& source_name) {
  if (!document.IsDefined() || document.IsNull())
    throw InputError(source_name, "the world file is empty; expected a map of keys such as "
                                  "name, arena, robot and obstacles");
  try {
    return ReadWorld(Mapping(Value(document, "", source_name, {1, 1})), source_name);
  } catch (const YAML::Exception& e) {
    // Only reached on yaml-cpp surprises; the checks above throw InputError.
    const yaml::Where at = yaml::WhereOf(e.mark);
    throw InputError(source_name, at.line, at.column, e.msg);
  }
}

std::string ReadWorldText(const std::string& path) {
  // Regular files only, checked before reading: a FIFO or /dev/zero fails at once.
  return ReadTextFile(path, "world file", kMaxFileBytes);
}

}  // namespace

WorldDef LoadWorldFromString(const std::string& yaml_text, const std::string& source_name) {
  return ReadDocument(yaml::ParseDocument(yaml_text, source_name), source_name);
}

WorldDef LoadWorld(const std::string& path) { return LoadWorldFromString(ReadWorldText(path), path); }

WorldDef LoadWorld(const std::string& path, const std::vector<WorldOverride>& overrides) {
  const YAML::Node document = yaml::ParseDocument(ReadWorldText(path), path);
  if (!document.IsMap()) return ReadDocument(document, path);  // the file's own error
  const std::vector<yaml::Where> places = yaml::ApplyOverrides(document, overrides, path);
  try {
    return ReadDocument(document, path);
  } catch (const InputError& e) {
    // An overridden value has no place in the file: report at its key's.
    yaml::Where at{e.line(), e.column()};
    for (size_t i = 0; at.line == 0 && i < places.size(); ++i) {
      const std::string& key = overrides[i].key;
      const std::string last = key.substr(key.rfind('.') + 1);
      if (i + 1 == places.size() || e.message().find(last) != std::string::npos) at = places[i];
    }
    throw InputError(e.file(), at.line, at.column, e.message() + " " + yaml::DescribeOverrides(overrides));
  }
}

}  // namespace dynav
