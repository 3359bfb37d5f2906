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
