// The first obstacles of a paper run, computed apart from this code: pins the
// order of the draws, which every compiler must keep.
#include "dynav/simulation.h"

#include <gtest/gtest.h>

#include "dynav/world_loader.h"

namespace dynav {
namespace {

// table1-sparse (100 x 100, radius 5.5, speed 1 fixed, spawn clearance 3),
// run 0 of seed 1. Python, with mix() and M from tests/random_test.cc:
//
//   def uniforms(seed):                  # Random(seed).Uniform()
//       s = seed
//       while True:
//           yield (mix(s) >> 11) * 2.0**-53
//           s = (s + 0x9E3779B97F4A7C15) & M
//   u = uniforms(mix((mix(1) + 0) & M))  # RunSeed(1, 0)
//   y = 5.5 + 89.0 * next(u); x = 5.5 + 89.0 * next(u)   # y first
//   heading = 6.283185307179586 * next(u)
//
// Neither obstacle falls within 8.5 of the start or goal centre or of the
// other, so no draw is rejected.
TEST(ObstaclePlacementTest, FirstObstaclesOfTableOneRunZero) {
  WorldDef world = LoadWorld(DYNAV_SOURCE_DIR "/worlds/paper/table1-sparse.yaml");
  world.seed = 1;
  const std::vector<ObstacleSpec> obstacles = PlaceObstacles(world, 0);
  ASSERT_EQ(obstacles.size(), 5u);
  EXPECT_EQ(obstacles[0].position.x(), 91.98724874711559);
  EXPECT_EQ(obstacles[0].position.y(), 67.2225803719104);
  EXPECT_EQ(obstacles[1].position.x(), 37.452126904837186);
  EXPECT_EQ(obstacles[1].position.y(), 77.25245045089328);
  // cos and sin of the headings 2.6802108894506556 and 5.31159147619138;
  // libm may round the last bit differently (docs/REPRODUCIBILITY.md).
  EXPECT_NEAR(obstacles[0].velocity.x(), -0.8954382107429866, 1e-15);
  EXPECT_NEAR(obstacles[0].velocity.y(), 0.4451858159705886, 1e-15);
  EXPECT_NEAR(obstacles[1].velocity.x(), 0.5639840852910784, 1e-15);
  EXPECT_NEAR(obstacles[1].velocity.y(), -0.8257856571401477, 1e-15);
  EXPECT_EQ(obstacles[0].radius, 5.5);
}

}  // namespace
}  // namespace dynav
