// ORCA's geometry (src/plan/orca.h) against oracles of its own: a brute
// force over a fine velocity grid for the 2-D and 3-D linear programs, the
// closed-form closest approach of two linear motions for the half-planes'
// promise, and the exact mirror symmetry of two agents meeting head-on.
#include "plan/orca.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace dynav {
namespace {

Vec2 RandomVelocityInDisk(std::mt19937& random, double radius) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (;;) {
    const Vec2 v(unit(random), unit(random));
    if (v.squaredNorm() <= 1.0) return radius * v;
  }
}

// The smallest centre distance of two disks moving linearly from distance
// vector p (b - a) with relative velocity v (a's minus b's) over [0, t].
double ClosestApproach(const Vec2& p, const Vec2& v, double t) {
  const double v2 = v.squaredNorm();
  const double s = v2 > 0 ? std::clamp(p.dot(v) / v2, 0.0, t) : 0.0;
  return (p - s * v).norm();
}

// The brute force over the grid of spacing h inside D(0, max_speed): the
// feasible point nearest preferred (distance, or inf when none), and the
// least largest violation of soft among the points that keep hard.
struct GridOptimum {
  double nearest = std::numeric_limits<double>::infinity();
  double min_max_violation = std::numeric_limits<double>::infinity();
};

// The grid spans centre +- half_width.
GridOptimum GridBruteForce(const std::vector<OrcaHalfPlane>& hard, const std::vector<OrcaHalfPlane>& soft,
                       double max_speed, const Vec2& preferred, double h, const Vec2& centre, double half_width) {
  GridOptimum g;
  const int n = static_cast<int>(std::floor(half_width / h));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const Vec2 v = centre + Vec2(i * h, j * h);
      if (v.norm() > max_speed) continue;
      bool keeps_hard = true;
      for (const OrcaHalfPlane& p : hard)
        if (p.Violation(v) > 0) keeps_hard = false;
      if (!keeps_hard) continue;
      double worst = -std::numeric_limits<double>::infinity();
      for (const OrcaHalfPlane& p : soft) worst = std::max(worst, p.Violation(v));
      g.min_max_violation = std::min(g.min_max_violation, worst);
      if (worst <= 0) g.nearest = std::min(g.nearest, (v - preferred).norm());
    }
  return g;
}

// 10,000 random neighbour sets as the paper's circle meets them (radius 1.5,
// max speed 2, tau 10, time step 0.25), some with one or two wall segments:
// where the 2-D program is feasible its velocity is feasible and at least as
// near the preferred velocity as every feasible grid point; where it is not,
// no grid point is feasible and the 3-D program's largest violation is no
// worse than the grid's least.
TEST(OrcaTest, LinearProgramsMatchBruteForceOn10000RandomNeighbourSets) {
  std::mt19937 random(2011);
  std::uniform_int_distribution<int> count(1, 8), walls(0, 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double max_speed = 2.0, h = 0.025, tau = 10.0, tau_obst = 10.0, dt = 0.25;
  int feasible = 0, infeasible = 0, coarse = 0, with_walls = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    SCOPED_TRACE(trial);
    OrcaAgent a;
    a.radius = 1.5, a.max_speed = max_speed;
    a.velocity = RandomVelocityInDisk(random, max_speed);
    a.pref_velocity = RandomVelocityInDisk(random, 1.3 * max_speed);
    std::vector<OrcaHalfPlane> hard, soft;
    const int wall_count = trial % 3 == 0 ? walls(random) : 0;
    for (int k = 0; k < wall_count; ++k) {
      // A wall 1.6 to 9 from A, clear of it, in a random direction.
      const Vec2 normal = RandomVelocityInDisk(random, 1.0).normalized();
      const Vec2 foot = (1.6 + 7.4 * unit(random)) * normal, along(-normal.y(), normal.x());
      const OrcaSegment wall{foot - 5 * unit(random) * along, foot + 5 * unit(random) * along};
      hard.push_back(SegmentHalfPlane(a, wall, tau_obst, dt));
    }
    with_walls += wall_count > 0;
    const int n = count(random);
    for (int k = 0; k < n; ++k) {
      OrcaAgent b;
      b.radius = 1.5;
      b.position = RandomVelocityInDisk(random, 12.0);
      b.velocity = RandomVelocityInDisk(random, max_speed);
      b.avoids = unit(random) < 0.7;
      soft.push_back(AgentHalfPlane(a, b, tau, dt));
    }
    std::vector<OrcaHalfPlane> all = hard;
    all.insert(all.end(), soft.begin(), soft.end());
    const GridOptimum grid = GridBruteForce(hard, soft, max_speed, a.pref_velocity, h, Vec2::Zero(), max_speed);
    Vec2 v;
    if (SolveOrcaLinearProgram2(all, max_speed, a.pref_velocity, &v)) {
      ++feasible;
      EXPECT_LE(v.norm(), max_speed + 1e-9);
      EXPECT_LE(MaxViolation(all, v), 1e-7);
      const double lp = (v - a.pref_velocity).norm();
      EXPECT_LE(lp, grid.nearest + 1e-9);
      // Within a grid cell's diagonal of the grid's best, unless the
      // feasible set is too thin for the grid to hold a point near the
      // optimum (a narrow wedge): then a grid 16 times finer around it comes
      // at least 4 times closer, as the grid converges on the optimum.
      if (grid.nearest > lp + h * std::sqrt(2.0)) {
        ++coarse;
        const GridOptimum fine = GridBruteForce(hard, soft, max_speed, a.pref_velocity, h / 16, v, 4 * h);
        EXPECT_LE(fine.nearest - lp, (grid.nearest - lp) / 4) << "the grid misses the optimum by " << grid.nearest - lp;
      }
    } else {
      ++infeasible;
      EXPECT_EQ(grid.nearest, std::numeric_limits<double>::infinity()) << "a feasible grid velocity exists";
      if (grid.min_max_violation == std::numeric_limits<double>::infinity()) continue;  // walls too close together
      const Vec2 w = SolveOrcaLinearProgram3(hard, soft, max_speed);
      EXPECT_LE(w.norm(), max_speed + 1e-9);
      EXPECT_LE(MaxViolation(hard, w), 1e-7);
      EXPECT_LE(MaxViolation(soft, w), grid.min_max_violation + 1e-7);
    }
  }
  EXPECT_GT(infeasible, 300);  // the 3-D program is exercised
  EXPECT_GT(feasible, 3000);
  EXPECT_GT(with_walls, 1500);
  EXPECT_LT(coarse, feasible / 20);  // thin feasible sets are rare
  std::printf("feasible %d, infeasible %d, thinner than the grid %d\n", feasible, infeasible, coarse);
}

// ORCA_A|B with B passive (A takes all of u): every velocity in it keeps the
// disks apart for tau, by the closed-form closest approach.
TEST(OrcaTest, APassiveNeighboursHalfPlaneIsCollisionFreeForTheTimeHorizon) {
  std::mt19937 random(7);
  const double tau = 4.0;
  int tested = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    OrcaAgent a, b;
    a.radius = 0.5, b.radius = 1.5, b.avoids = false;
    a.velocity = RandomVelocityInDisk(random, 2.0);
    b.position = RandomVelocityInDisk(random, 10.0);
    b.velocity = RandomVelocityInDisk(random, 1.0);
    if (b.position.norm() <= a.radius + b.radius) continue;
    const OrcaHalfPlane plane = AgentHalfPlane(a, b, tau, 1.0);
    for (int k = 0; k < 20; ++k) {
      const Vec2 v = RandomVelocityInDisk(random, 3.0);
      if (plane.Violation(v) > -1e-9) continue;
      ++tested;
      EXPECT_GE(ClosestApproach(b.position, v - b.velocity, tau), a.radius + b.radius - 1e-9) << trial;
    }
  }
  EXPECT_GT(tested, 10000);
}

// Overlapping already, the velocity obstacle is that of one time step:
// every velocity in the half-plane has the disks apart after that step.
TEST(OrcaTest, OverlappingDisksArePartedWithinOneTimeStep) {
  std::mt19937 random(5);
  const double dt = 0.25;
  int tested = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    OrcaAgent a, b;
    a.radius = 1.5, b.radius = 1.5, b.avoids = false;
    a.velocity = RandomVelocityInDisk(random, 2.0);
    b.position = RandomVelocityInDisk(random, 2.9);
    b.velocity = RandomVelocityInDisk(random, 2.0);
    const OrcaHalfPlane plane = AgentHalfPlane(a, b, 10.0, dt);
    for (int k = 0; k < 20; ++k) {
      const Vec2 v = RandomVelocityInDisk(random, 30.0);
      if (plane.Violation(v) > -1e-9) continue;
      ++tested;
      EXPECT_GE((b.position + dt * b.velocity - dt * v).norm(), 3.0 - 1e-9) << trial;
    }
  }
  EXPECT_GT(tested, 5000);
}

// A wall's half-plane: every velocity in it keeps A's disk off the segment
// for time_horizon_obst (the nearest point of the segment to the moving
// centre, sampled finely along the motion).
TEST(OrcaTest, ASegmentsHalfPlaneIsCollisionFreeForTheTimeHorizon) {
  std::mt19937 random(11);
  const double tau = 3.0;
  int tested = 0;
  for (int trial = 0; trial < 500; ++trial) {
    OrcaAgent a;
    a.radius = 0.5;
    const OrcaSegment wall{RandomVelocityInDisk(random, 6.0), RandomVelocityInDisk(random, 6.0)};
    if ((NearestOnSegment(wall, a.position)).norm() <= a.radius) continue;
    const OrcaHalfPlane plane = SegmentHalfPlane(a, wall, tau, 1.0);
    for (int k = 0; k < 20; ++k) {
      const Vec2 v = RandomVelocityInDisk(random, 3.0);
      if (plane.Violation(v) > -1e-9) continue;
      ++tested;
      double closest = std::numeric_limits<double>::infinity();
      for (int s = 0; s <= 300; ++s) {
        const Vec2 p = a.position + (tau * s / 300) * v;
        closest = std::min(closest, (NearestOnSegment(wall, p) - p).norm());
      }
      EXPECT_GE(closest, a.radius - 1e-9) << trial;
    }
  }
  EXPECT_GT(tested, 2000);
}

// Two agents of the paper's circle (radius 1.5, max speed 2, preferred
// speed 1, tau 10, time step 0.25) start 20 apart, each heading for the
// other's start. ORCA is symmetric, so B's state is A's mirrored through
// the midpoint at every step, bit for bit; they pass without contact (the
// closest approach of every step's linear motion) and both arrive.
TEST(OrcaTest, TwoAgentsHeadOnPassWithoutContactSymmetrically) {
  const double dt = 0.25;
  OrcaParams params;  // the paper's: neighbour distance 15, 10 neighbours, tau 10
  std::vector<OrcaAgent> agents(2);
  agents[0].position = Vec2(-10, 0), agents[1].position = Vec2(10, 0);
  const Vec2 goals[2] = {Vec2(10, 0), Vec2(-10, 0)};
  for (OrcaAgent& a : agents) a.radius = 1.5, a.max_speed = 2.0;
  double closest = std::numeric_limits<double>::infinity(), widest = 0.0;
  int step = 0;
  for (; step < 400; ++step) {
    bool arrived = true;
    for (int i = 0; i < 2; ++i) {
      const Vec2 to_goal = goals[i] - agents[i].position;
      agents[i].pref_velocity = to_goal.norm() > 1.0 ? Vec2(to_goal.normalized()) : to_goal;
      arrived = arrived && to_goal.norm() < agents[i].radius;
    }
    if (arrived) break;
    const std::vector<Vec2> v = OrcaVelocities(agents, {}, params, dt);
    ASSERT_EQ(v[1].x(), -v[0].x()) << step;
    ASSERT_EQ(v[1].y(), -v[0].y()) << step;
    closest = std::min(closest, ClosestApproach(agents[1].position - agents[0].position, v[0] - v[1], dt));
    for (int i = 0; i < 2; ++i) {
      agents[i].velocity = v[i];
      agents[i].position += v[i] * dt;
    }
    ASSERT_EQ(agents[1].position.x(), -agents[0].position.x()) << step;
    ASSERT_EQ(agents[1].position.y(), -agents[0].position.y()) << step;
    widest = std::max(widest, std::abs(agents[0].position.y()));
  }
  EXPECT_LT(step, 400);                // both arrived
  EXPECT_GT(closest, 3.0 - 1e-9);      // never touched (radii 1.5 + 1.5)
  EXPECT_GT(widest, 1.0);              // by stepping aside, not through each other
}

// The k-d tree's neighbours are the brute force's: within neighbor_dist,
// the max_neighbors nearest, nearest first.
TEST(OrcaTest, NeighboursAreTheNearestWithinTheNeighbourDistance) {
  std::mt19937 random(3);
  std::vector<OrcaAgent> agents(300);
  for (OrcaAgent& a : agents) a.position = RandomVelocityInDisk(random, 60.0);
  const OrcaNeighbourIndex index(agents);
  OrcaParams params;
  params.neighbor_dist = 9.0, params.max_neighbors = 7;
  std::vector<int> got;
  for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
    std::vector<std::pair<double, int>> all;
    for (int j = 0; j < static_cast<int>(agents.size()); ++j) {
      const double d2 = (agents[j].position - agents[i].position).squaredNorm();
      if (j != i && d2 < 81.0) all.emplace_back(d2, j);
    }
    std::sort(all.begin(), all.end());
    std::vector<int> want;
    for (size_t k = 0; k < all.size() && k < 7; ++k) want.push_back(all[k].second);
    index.Neighbours(i, params, &got);
    EXPECT_EQ(got, want) << i;
  }
}

}  // namespace
}  // namespace dynav
