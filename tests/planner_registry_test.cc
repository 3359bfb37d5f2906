// Planner types by name: a type registered from its own file is found by a
// world file's `type:`, its keys are checked where they stand, and the
// simulation plays it.
#include "dynav/planner_registry.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "dynav/validate_world.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

// A type of the test's own: its keys described once.
enum class Mood { kCalm, kEager };
struct PatientParams final : PlannerParamsOf<PatientParams> {
  double patience = 0;
  Mood mood = Mood::kCalm;
  void Visit(ParamVisitor& v) override {
    v.Number("patience", &patience, 0, 100);
    v.Choice("mood", &mood, {"calm", "eager"});
  }
};

// Waits `patience` ticks, then heads for the goal one cell at a time (x first).
class PatientPlanner : public Planner {
 public:
  explicit PatientPlanner(const PlannerDef& def)
      : patience_(static_cast<int>(def.Params<PatientParams>().patience)) {}
  PlanOutput Plan(const PlanningGrid&, const RobotState& robot, const std::vector<SensedObstacle>&,
                  Cell goal, CostLayer*) override {
    PlanOutput out;
    if (patience_-- > 0) return out;
    out.command.vx = goal.x > robot.cell.x ? 1 : goal.x < robot.cell.x ? -1 : 0;
    out.command.vy = out.command.vx != 0 ? 0 : goal.y > robot.cell.y ? 1 : goal.y < robot.cell.y ? -1 : 0;
    return out;
  }

 private:
  int patience_;
};

const PlannerRegistrar kPatient(RegistrationOf<PatientParams, PatientPlanner>("test-patient"));

// Counts its waits and moves with counters its registration declares; with
// count_undeclared it also counts one it does not declare.
struct CountingParams final : PlannerParamsOf<CountingParams> {
  int count_undeclared = 0;
  void Visit(ParamVisitor& v) override { v.Integer("count_undeclared", &count_undeclared, 0, 1); }
};
class CountingPlanner : public PatientPlanner {
 public:
  explicit CountingPlanner(const PlannerDef& def)
      : PatientPlanner(WithPatience(def)), undeclared_(def.Params<CountingParams>().count_undeclared == 1) {}
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot, const std::vector<SensedObstacle>& obstacles,
                  Cell goal, CostLayer* cost) override {
    PlanOutput out = PatientPlanner::Plan(grid, robot, obstacles, goal, cost);
    const bool waits = out.command.vx == 0 && out.command.vy == 0;
    out.diagnostics.counters.push_back(CounterIncrement{waits ? "waits" : "moves_made"});
    if (undeclared_) out.diagnostics.counters.push_back(CounterIncrement{"surprise"});
    return out;
  }

 private:
  static PlannerDef WithPatience(PlannerDef def) {
    auto patient = std::make_unique<PatientParams>();
    patient->patience = 3;
    def.params = AnyPlannerParams(std::move(patient));
    return def;
  }
  bool undeclared_;
};
const PlannerRegistrar kCounting(
    RegistrationOf<CountingParams, CountingPlanner>("test-counting", {"waits", "moves_made"}));

const char* kPatientWorld =
    "name: patient\n"
    "arena: {width: 20, height: 20}\n"
    "robot: {start: [1, 1], goal: [6, 3]}\n"
    "obstacles: {count: 0}\n"
    "planners:\n"
    "  P: {type: test-patient, patience: 4, mood: eager}\n"
    "  A: {type: astar}\n";

TEST(PlannerRegistryTest, TypesAreListedByName) {
  std::vector<std::string> names;
  for (const PlannerRegistration* type : PlannerTypes()) names.push_back(type->type);
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* type : {"astar", "astar-apf", "oracle", "predictive", "test-patient"})
    EXPECT_NE(std::find(names.begin(), names.end(), type), names.end()) << type;
  EXPECT_NE(FindPlannerType("test-patient"), nullptr);
  EXPECT_EQ(FindPlannerType("nope"), nullptr);
  EXPECT_THROW(RegisterPlanner(RegistrationOf<NoParams, PatientPlanner>("astar")), std::logic_error);
  EXPECT_THROW(RegisterPlanner(PlannerRegistration{"incomplete", nullptr, nullptr}), std::logic_error);
  EXPECT_EQ(ParamKeys(*FindPlannerType("test-patient")), (std::vector<std::string>{"patience", "mood"}));
}

// A type's counters are the run's: summed over its ticks into the record,
// named by its registration, and a world's counter columns are its
// planners' counters by name.
TEST(PlannerRegistryTest, ATypesCountersAreSummedIntoItsRecords) {
  WorldDef world = LoadWorldFromString(
      "name: counting\n"
      "arena: {width: 20, height: 20}\n"
      "robot: {start: [1, 1], goal: [6, 3]}\n"
      "obstacles: {count: 0}\n"
      "planners:\n"
      "  K: {type: test-counting}\n"
      "  B: {type: astar-apf}\n",
      "counting.yaml");
  EXPECT_EQ(CounterNames(world), (std::vector<std::string>{"moves_made", "repulsion_ticks", "waits"}));
  const RunRecord record = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(record.outcome, Outcome::kReached);
  // Three waits, then 5 + 2 moves one cell at a time.
  EXPECT_EQ(record.counters, (std::vector<std::pair<std::string, long long>>{{"waits", 3}, {"moves_made", 7}}));
  EXPECT_EQ(CounterValue(record, "moves_made"), record.moves - 3);
  EXPECT_EQ(CounterValue(record, "repulsion_ticks"), 0);  // not K's
  // B's counter is there from the first tick, 0 in a world without threats.
  EXPECT_EQ(SimulateRun(world, world.planners[1], 0).counters,
            (std::vector<std::pair<std::string, long long>>{{"repulsion_ticks", 0}}));

  world.planners[0].MutableParams<CountingParams>().count_undeclared = 1;
  try {
    SimulateRun(world, world.planners[0], 0);
    FAIL() << "an undeclared counter was counted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'surprise'"), std::string::npos) << e.what();
  }
  for (const char* bad : {"", "Waits", "two words", "9lives", "distance", "hit", "message"}) {
    EXPECT_FALSE(IsCounterName(bad)) << bad;
    EXPECT_THROW(RegisterPlanner(RegistrationOf<NoParams, PatientPlanner>("test-bad-counter", {bad})),
                 std::logic_error)
        << bad;
  }
  EXPECT_TRUE(IsCounterName("moves_made2"));
}

TEST(PlannerRegistryTest, AWorldFileFindsARegisteredTypeAndItsKeys) {
  const WorldDef world = LoadWorldFromString(kPatientWorld, "patient.yaml");
  ASSERT_EQ(world.planners.size(), 2u);
  const PlannerDef& p = world.planners[0];
  EXPECT_EQ(p.type, "test-patient");
  EXPECT_EQ(p.Params<PatientParams>().patience, 4.0);
  EXPECT_EQ(p.Params<PatientParams>().mood, Mood::kEager);
  EXPECT_EQ(world.planners[1].type, "astar");
  // 4 waits, then 5 + 2 moves: reached after 11 moves.
  const RunRecord r = SimulateRun(world, p, 0);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_EQ(r.moves, 11);
  EXPECT_DOUBLE_EQ(r.distance, 7.0);
  // The world as run reads back with the same type and numbers.
  const WorldDef again = LoadWorldFromString(FormatWorldYaml(world), "again.yaml");
  EXPECT_EQ(again.planners[0].type, "test-patient");
  EXPECT_EQ(again.planners[0].Params<PatientParams>().patience, 4.0);
  EXPECT_EQ(again.planners[0].Params<PatientParams>().mood, Mood::kEager);
}

void ExpectError(const std::string& yaml, const std::string& message) {
  try {
    LoadWorldFromString(yaml, "bad.yaml");
    FAIL() << "no error for " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(PlannerRegistryTest, ARegisteredTypesKeysAreCheckedAtTheKey) {
  ExpectError("planners:\n  P: {type: test-patient, patience: 101}\n",
              "bad.yaml:2:37: error: planners.P.patience: must be in [0, 100], got 101");
  ExpectError("planners:\n  P: {type: test-patient, mood: grumpy}\n", "bad.yaml:2:33: error: planners.P.mood");
  ExpectError("planners:\n  A: {type: astar, patience: 3}\n",
              "bad.yaml:2:20: error: planners.A.patience applies to type test-patient only, and "
              "planner A has type astar");
  ExpectError("planners:\n  P: {type: test-patient, influence_radius: 3}\n",
              "planners.P.influence_radius applies to type astar-apf only");
  ExpectError("planners:\n  P: {type: test-patiant}\n", "bad.yaml:2:13: error: planners.P.type");
}

TEST(PlannerRegistryTest, AnUnregisteredTypeIsNotBuilt) {
  PlannerDef def;
  def.name = "X";
  def.type = "nobody";
  EXPECT_THROW(CreatePlanner(def), std::invalid_argument);
}

// A code-built world is held to the bounds a world file is: the same
// description checks both.
TEST(PlannerRegistryTest, ValidateWorldChecksEveryTypesParameters) {
  WorldDef world = LoadWorldFromString(kPatientWorld, "patient.yaml");
  world.planners[0].MutableParams<PatientParams>().patience = 101;
  try {
    ValidateWorld(world);
    FAIL() << "patience 101 passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planners.P.patience: must be in [0, 100], got 101"), std::string::npos)
        << e.what();
  }
  world = LoadWorldFromString(kPatientWorld, "patient.yaml");
  world.planners[1].params = AnyPlannerParams(std::make_unique<PatientParams>());  // A, astar
  EXPECT_THROW(ValidateWorld(world), InputError);
  // With no parameters a planner has its type's defaults.
  world = LoadWorldFromString(kPatientWorld, "patient.yaml");
  world.planners[0].params = AnyPlannerParams();
  EXPECT_NO_THROW(ValidateWorld(world));
  EXPECT_EQ(world.planners[0].Params<PatientParams>().patience, 0.0);
}

}  // namespace
}  // namespace dynav
