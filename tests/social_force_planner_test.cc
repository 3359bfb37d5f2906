// Planner `type: social-force`: its keys (the 1995 paper's names) through
// the registry and the loader, and its moves in an open arena.
#include <gtest/gtest.h>

#include "dynav/input_error.h"
#include "dynav/planner.h"
#include "dynav/planner_registry.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"

namespace dynav {
namespace {

TEST(SocialForcePlannerTest, ItsKeysAreThePapersNamesReadAndChecked) {
  const PlannerRegistration* sf = FindPlannerType("social-force");
  ASSERT_NE(sf, nullptr);
  EXPECT_EQ(ParamKeys(*sf),
            (std::vector<std::string>{"v0", "tau", "V0", "sigma", "delta_t", "U0", "R", "phi", "c", "toward"}));
  const WorldDef world =
      LoadWorldFromString("planners:\n  S: {type: social-force, V0: 3, v0: 1.2, sigma: 0.5}\n", "good.yaml");
  ASSERT_EQ(world.planners.size(), 1u);
  try {
    LoadWorldFromString("planners:\n  S: {type: social-force, sigma: 0}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.yaml:2:34: error: planners.S.sigma: must be > 0, got 0");
  }
  try {
    LoadWorldFromString("planners:\n  S: {type: social-force, c: 2}\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:2:30: error: planners.S.c: must be in [0, 1]", 0), 0u)
        << e.what();
  }
}

// No obstacle and walls far: the force is the driving term, whose one-tick
// step from standing is v0 e (tau 1), so the robot walks towards the goal
// and arrives.
TEST(SocialForcePlannerTest, AnOpenArenaIsCrossedToTheGoal) {
  const WorldDef world = LoadWorldFromString(
      "arena: {width: 30, height: 20}\nrobot: {start: [2, 2], goal: [20, 10]}\nobstacles: {count: 0}\n"
      "planners:\n  S: {type: social-force}\n",
      "open.yaml");
  const RunRecord r = SimulateRun(world, world.planners[0], 0);
  EXPECT_EQ(r.outcome, Outcome::kReached);
  EXPECT_LE(r.moves, 18 + 8);  // no detours beyond the straight moves' count
}

}  // namespace
}  // namespace dynav
