// SPL's shortest distance against the paper's own unobstructed runs.
#include "dynav/spl.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dynav {
namespace {

// SPL's shortest distance in the paper worlds is the paper's own
// unobstructed run: 97 diagonal moves at v_max 1 (137.1787), 48 diagonal
// double moves at v_max 2 (135.7645). The cost-to-go is summed in float
// (planner C's terminal cost), so to about 1e-6 relative.
TEST(SplTest, ShortestDistanceIsThePapersUnobstructedRun) {
  WorldDef world;
  EXPECT_NEAR(FreeShortestDistance(world), 97 * std::sqrt(2.0), 2e-4);
  world.robot.max_speed = 2;
  EXPECT_NEAR(FreeShortestDistance(world), 48 * 2 * std::sqrt(2.0), 2e-4);
  RunRecord r;
  r.outcome = Outcome::kReached;
  r.distance = 200.0;
  EXPECT_DOUBLE_EQ(Spl(100.0, r), 0.5);
  r.outcome = Outcome::kCrashed;
  EXPECT_DOUBLE_EQ(Spl(100.0, r), 0.0);
}

}  // namespace
}  // namespace dynav
