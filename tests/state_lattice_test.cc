// The state lattice of planners C and O for continuous robots
// (src/plan/state_lattice.cc): its earliest arrival against a brute force
// over every primitive sequence, its plans replayed through the simulator's
// motion and sweeps, and O and C in small worlds (docs/MODEL.md, "Planners C
// and O").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "collision/swept_arc.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "plan/predictive_planner.h"
#include "plan/state_lattice.h"
#include "collision/robot_motion.h"

namespace dynav {
namespace {

constexpr int kLatticeDepth = 4;  // ticks the brute force enumerates

// The limits of every world here: max_speed 1, max_accel 0.5, max_omega 1,
// max_alpha 0.5 (worlds/kinematics/'s).
KinematicsDef TestKinematics(RobotModel model) {
  KinematicsDef k;
  k.model = model;
  k.max_speed = 1.0;
  k.max_accel = 0.5;
  k.max_omega = 1.0;
  k.max_alpha = 0.5;
  return k;
}

// A small world: an 8 x 8 arena with a few static cells, two or three disks
// moving in straight lines (the future given directly), the goal 2 to 3
// cells from the start, goal tolerance 0.5.
struct LatticeCase {
  WorldDef world;
  ObstacleFuture future;
  RobotState robot;
};

LatticeCase MakeLatticeCase(RobotModel model, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LatticeCase c;
  WorldDef& w = c.world;
  w.arena.width = w.arena.height = 8;
  w.arena.blocked.assign(64, 0);
  w.robot.kinematics = TestKinematics(model);
  w.robot.radius = 0.4;
  w.robot.goal_tolerance = 0.5;
  w.robot.start = Cell{1 + static_cast<int>(unit(*rng) * 3), 1 + static_cast<int>(unit(*rng) * 3)};
  do {
    w.robot.goal = Cell{w.robot.start.x + static_cast<int>(unit(*rng) * 4), w.robot.start.y + static_cast<int>(unit(*rng) * 4)};
    const double d = (CellCentre(w.robot.goal) - CellCentre(w.robot.start)).norm();
    if (d >= 2.0 && d <= 3.2) break;
  } while (true);
  for (int k = 0; k < 3; ++k) {
    const Cell s{static_cast<int>(unit(*rng) * 8), static_cast<int>(unit(*rng) * 8)};
    if (!(s == w.robot.start) && !(s == w.robot.goal)) w.arena.blocked[s.y * 8 + s.x] = 1;
  }
  const int count = 2 + static_cast<int>(unit(*rng) * 2);
  c.future.substeps = 4;
  std::vector<Vec2> from(count), velocity(count);
  for (int i = 0; i < count; ++i) {
    c.future.radii.push_back(0.3 + 0.5 * unit(*rng));
    from[i] = Vec2(8 * unit(*rng), 8 * unit(*rng));
    velocity[i] = Vec2(2 * unit(*rng) - 1, 2 * unit(*rng) - 1);
  }
  for (int b = 0; b <= kLatticeDepth * c.future.substeps; ++b) {
    std::vector<Vec2> at(count);
    for (int i = 0; i < count; ++i) at[i] = from[i] + velocity[i] * (double(b) / c.future.substeps);
    c.future.AddBoundary(at);
  }
  c.robot.cell = w.robot.start;
  c.robot.radius = w.robot.radius;
  c.robot.kinematics = w.robot.kinematics;
  c.robot.position = CellCentre(w.robot.start);
  c.robot.heading = 2 * M_PI * unit(*rng) - M_PI;
  return c;
}

// One tick as the simulator plays it (src/sim/simulation.cc,
// AdvanceContinuous): the limits, the exact path, the static sweep and the
// per-substep sweep against every disk. False on an invalid command or a
// contact; else robot moves on.
bool PlayTick(const LatticeCase& c, int tick, const MoveCommand& command, RobotState* robot) {
  if (!ContinuousCommandProblem(*robot, command).empty()) return false;
  const Arc path = ContinuousPath(*robot, command);
  const ArenaDef& arena = c.world.arena;
  if (SweepArcStatic(path, robot->radius, arena.width, arena.height,
                     [&arena](int x, int y) { return arena.IsBlocked(Cell{x, y}); })
          .hit)
    return false;
  const int s_count = c.future.substeps;
  for (int s = 0; s < s_count; ++s) {
    const Arc piece = path.Piece(double(s) / s_count, double(s + 1) / s_count);
    for (int i = 0; i < c.future.count(); ++i)
      if (SweepArcCircle(piece, c.future.At(tick * s_count + s, i), c.future.At(tick * s_count + s + 1, i),
                         c.future.radii[i] + robot->radius)
              .hit)
        return false;
  }
  FinishContinuousMove(path, command, robot);
  return true;
}

bool AtLatticeGoal(const WorldDef& w, const RobotState& robot) {
  return robot.cell == w.robot.goal ||
         (robot.position - CellCentre(w.robot.goal)).norm() < w.robot.EffectiveGoalTolerance();
}

// The least arrival tick over every sequence of the lattice's controls of
// at most `depth` ticks (the simulator judging each tick), or -1.
int BruteForceArrival(const LatticeCase& c, const StateLattice& lattice, const RobotState& robot, int tick,
                      int best) {
  if (AtLatticeGoal(c.world, robot)) return tick;
  if (tick + 1 >= (best < 0 ? kLatticeDepth + 1 : best)) return best;
  for (int k = 0; k < lattice.control_count(); ++k) {
    RobotState next = robot;
    if (!PlayTick(c, tick, lattice.CommandOf(k), &next)) continue;
    best = BruteForceArrival(c, lattice, next, tick + 1, best);
  }
  return best;
}

// Replays a plan through the simulator's tick: every command is accepted,
// no tick has a contact, the poses are the plan's.
void ExpectPlanReplays(const LatticeCase& c, const LatticePlan& plan) {
  RobotState robot = c.robot;
  for (int t = 0; t < plan.ticks; ++t) {
    ASSERT_TRUE(PlayTick(c, t, plan.commands[t], &robot)) << "tick " << t;
    EXPECT_EQ(robot.position, plan.poses[t + 1].position) << "tick " << t;
    if (robot.kinematics.model == RobotModel::kUnicycle)
      EXPECT_EQ(robot.heading, plan.poses[t + 1].heading) << "tick " << t;
  }
  if (plan.reached) EXPECT_TRUE(AtLatticeGoal(c.world, robot));
}

void CheckAgainstBruteForce(RobotModel model, int cases) {
  std::mt19937 rng(model == RobotModel::kHolonomic ? 11 : 12);
  int reached = 0, merged_equal = 0;
  for (int k = 0; k < cases; ++k) {
    const LatticeCase c = MakeLatticeCase(model, &rng);
    LatticeQuery query;
    query.start = StateLattice::PoseOf(c.robot);
    query.horizon = kLatticeDepth;
    query.max_expansions = 1 << 30;
    // Bins far finer than any two distinct states: no merging, so A* must
    // find the brute force's arrival exactly.
    LatticeOptions fine;
    fine.position_bin = 1e-7;
    StateLattice unmerged(c.world, fine);
    const int expected = BruteForceArrival(c, unmerged, c.robot, 0, -1);
    const LatticePlan plan = unmerged.Search(c.future, query);
    ASSERT_EQ(plan.reached ? plan.ticks : -1, expected) << "case " << k;
    ExpectPlanReplays(c, plan);
    reached += expected >= 0;
    // The shipped bins merge states: never earlier than the brute force (a
    // theorem: its plans are sequences the brute force plays), and a plan
    // that replays. On these cases also never later (observed, not a
    // theorem: merging may drop the only earliest sequence).
    StateLattice shipped(c.world, LatticeOptions{});
    const LatticePlan merged = shipped.Search(c.future, query);
    if (expected < 0) {
      EXPECT_FALSE(merged.reached) << "case " << k;
    } else if (merged.reached) {
      EXPECT_GE(merged.ticks, expected) << "case " << k;
      EXPECT_EQ(merged.ticks, expected) << "case " << k;
      merged_equal += merged.ticks == expected;
    }
    ExpectPlanReplays(c, merged);
  }
  // Many cases reach the goal within the depth, so the comparison has teeth.
  EXPECT_GT(reached, cases / 3);
  std::printf("%d of %d cases reach within %d ticks; the shipped bins match the brute force in %d\n", reached,
              cases, kLatticeDepth, merged_equal);
}

TEST(StateLatticeTest, HolonomicArrivalIsTheBruteForcesEarliest) { CheckAgainstBruteForce(RobotModel::kHolonomic, 40); }

TEST(StateLatticeTest, UnicycleArrivalIsTheBruteForcesEarliest) { CheckAgainstBruteForce(RobotModel::kUnicycle, 60); }

// The deepest tick (at most kLatticeDepth) to which some sequence of the
// lattice's controls stays contact-free, the simulator judging each tick;
// a sequence that reaches the goal counts as surviving them all.
int BruteForceSurvival(const LatticeCase& c, const StateLattice& lattice, const RobotState& robot, int tick) {
  if (tick == kLatticeDepth || AtLatticeGoal(c.world, robot)) return kLatticeDepth;
  int deepest = tick;
  for (int k = 0; k < lattice.control_count() && deepest < kLatticeDepth; ++k) {
    RobotState next = robot;
    if (PlayTick(c, tick, lattice.CommandOf(k), &next))
      deepest = std::max(deepest, BruteForceSurvival(c, lattice, next, tick + 1));
  }
  return deepest;
}

// MakeLatticeCase's world with its disks replaced by four larger ones
// coming at the robot from 1.5 to 3 beyond contact at up to 1.5 a tick, so
// that in many cases no sequence survives the brute force's ticks.
LatticeCase MakeCrowdedCase(RobotModel model, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LatticeCase c = MakeLatticeCase(model, rng);
  c.future = ObstacleFuture{};
  c.future.substeps = 4;
  std::vector<Vec2> from, velocity;
  for (int i = 0; i < 4; ++i) {
    const double radius = 0.5 + 0.5 * unit(*rng), a = 2 * M_PI * unit(*rng);
    const Vec2 out(std::cos(a), std::sin(a));
    c.future.radii.push_back(radius);
    from.push_back(c.robot.position + out * (radius + c.robot.radius + 1.5 + 1.5 * unit(*rng)));
    velocity.push_back(-out * (0.5 + unit(*rng)) + Vec2(0.4 * unit(*rng) - 0.2, 0.4 * unit(*rng) - 0.2));
  }
  for (int b = 0; b <= kLatticeDepth * c.future.substeps; ++b) {
    std::vector<Vec2> at(from.size());
    for (size_t i = 0; i < from.size(); ++i) at[i] = from[i] + velocity[i] * (double(b) / c.future.substeps);
    c.future.AddBoundary(at);
  }
  return c;
}

// O's escape (LatticeQuery::deepest_first) with an unbounded budget finds
// the brute force's longest survival exactly (nothing merged), and with
// the shipped bins never a longer one than there is; its plans replay.
void CheckDeepestFirstAgainstBruteForce(RobotModel model, int cases) {
  std::mt19937 rng(model == RobotModel::kHolonomic ? 21 : 22);
  int boxed_in = 0;
  for (int k = 0; k < cases; ++k) {
    const LatticeCase c = MakeCrowdedCase(model, &rng);
    LatticeQuery query;
    query.start = StateLattice::PoseOf(c.robot);
    query.horizon = kLatticeDepth;
    query.exact = false;
    query.weight = 1.3;
    query.deepest_first = true;
    query.max_expansions = 1 << 30;
    LatticeOptions fine;
    fine.position_bin = 1e-7;
    StateLattice unmerged(c.world, fine);
    const int expected = BruteForceSurvival(c, unmerged, c.robot, 0);
    const LatticePlan plan = unmerged.Search(c.future, query);
    EXPECT_EQ(plan.reached ? kLatticeDepth : plan.ticks, expected) << "case " << k;
    ExpectPlanReplays(c, plan);
    StateLattice shipped(c.world, LatticeOptions{});
    const LatticePlan merged = shipped.Search(c.future, query);
    EXPECT_LE(merged.reached ? kLatticeDepth : merged.ticks, expected) << "case " << k;
    ExpectPlanReplays(c, merged);
    boxed_in += expected < kLatticeDepth;
  }
  // Cases with no way to survive make the comparison bite.
  EXPECT_GT(boxed_in, cases / 5);
  std::printf("%d of %d cases cannot survive %d ticks\n", boxed_in, cases, kLatticeDepth);
}

TEST(StateLatticeTest, HolonomicDeepestFirstFindsTheBruteForcesLongestSurvival) {
  CheckDeepestFirstAgainstBruteForce(RobotModel::kHolonomic, 40);
}

TEST(StateLatticeTest, UnicycleDeepestFirstFindsTheBruteForcesLongestSurvival) {
  CheckDeepestFirstAgainstBruteForce(RobotModel::kUnicycle, 40);
}

// Behind a wall of standing disks across its way (which the static
// cost-to-go guiding the search does not know), best-first spends its
// budget along the wall; deepest-first reaches the horizon within twice the
// horizon's expansions: why O's escape uses it.
TEST(StateLatticeTest, DeepestFirstReachesTheHorizonWhereBestFirstSpreads) {
  for (RobotModel model : {RobotModel::kHolonomic, RobotModel::kUnicycle}) {
    WorldDef w;
    w.arena.width = w.arena.height = 40;
    w.robot.kinematics = TestKinematics(model);
    w.robot.radius = 0.5;
    w.robot.start = Cell{5, 5};
    w.robot.goal = Cell{20, 5};
    RobotState robot;
    robot.kinematics = w.robot.kinematics;
    robot.radius = w.robot.radius;
    robot.position = CellCentre(w.robot.start);
    ObstacleFuture wall;  // disks of radius 1 at x = 10, y = 0, 1.5, ..., 30, standing still
    std::vector<Vec2> centres;
    for (double y = 0.0; y <= 30.0; y += 1.5) centres.push_back(Vec2(10.0, y)), wall.radii.push_back(1.0);
    const int horizon = 30;
    for (int b = 0; b <= horizon * wall.substeps; ++b) wall.AddBoundary(centres);
    StateLattice lattice(w, LatticeOptions{});
    LatticeQuery query;
    query.start = StateLattice::PoseOf(robot);
    query.horizon = horizon;
    query.exact = false;
    query.weight = 1.3;
    query.max_expansions = 2 * horizon;
    const LatticePlan best_first = lattice.Search(wall, query);
    query.deepest_first = true;
    const LatticePlan deepest = lattice.Search(wall, query);
    EXPECT_EQ(deepest.ticks, horizon) << RobotModelName(model);
    EXPECT_TRUE(deepest.complete) << RobotModelName(model);
    EXPECT_LT(best_first.ticks, horizon) << RobotModelName(model);
  }
}

// The lattice's static test (with its shortcuts) gives SweepArcStatic's
// verdict on 40,000 random moves of fast unicycles and holonomic robots in
// a 4 x 6 arena with two blocked cells, where most moves leave it.
TEST(StateLatticeTest, StaticTestIsTheSweepsVerdict) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int hits = 0, frees = 0;
  for (RobotModel model : {RobotModel::kHolonomic, RobotModel::kUnicycle}) {
    WorldDef w;
    w.arena.width = 4;
    w.arena.height = 6;
    w.arena.blocked.assign(24, 0);
    w.arena.blocked[2 * 4 + 1] = w.arena.blocked[4 * 4 + 2] = 1;
    w.robot.kinematics = TestKinematics(model);
    w.robot.kinematics.max_speed = 10.0;
    w.robot.kinematics.max_accel = 20.0;
    w.robot.kinematics.max_omega = M_PI;
    w.robot.kinematics.max_alpha = 2 * M_PI;
    w.robot.radius = 0.3 + 0.2 * unit(rng);
    w.robot.start = Cell{0, 0};
    w.robot.goal = Cell{3, 5};
    const StateLattice lattice(w, LatticeOptions{});
    const ArenaDef& arena = w.arena;
    for (int k = 0; k < 20000; ++k) {
      LatticePose pose;
      pose.position = Vec2(0.3 + 3.4 * unit(rng), 0.3 + 5.4 * unit(rng));
      pose.heading = 2 * M_PI * unit(rng);
      const LatticeControl& u = lattice.control(static_cast<int>(unit(rng) * lattice.control_count()));
      const Arc path = lattice.PathOf(pose, u);
      const bool hit = SweepArcStatic(path, w.robot.radius, 4, 6, [&arena](int x, int y) {
                         return arena.IsBlocked(Cell{x, y});
                       }).hit;
      ASSERT_EQ(lattice.StaticMoveIsFree(path), !hit) << "case " << k;
      hits += hit, frees += !hit;
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(frees, 1000);  // both verdicts are common
}

TEST(StateLatticeTest, ControlsKeepTheLimitsAndWaitingIsOneOfThem) {
  for (RobotModel model : {RobotModel::kHolonomic, RobotModel::kUnicycle}) {
    std::mt19937 rng(3);
    const LatticeCase c = MakeLatticeCase(model, &rng);
    const StateLattice lattice(c.world, LatticeOptions{});
    bool wait = false;
    for (int k = 0; k < lattice.control_count(); ++k) {
      RobotState robot = c.robot;
      const LatticeControl& u = lattice.control(k);
      wait |= u.velocity.squaredNorm() == 0.0 && u.speed == 0.0 && u.omega == 0.0;
      // From the state the control leaves, every successor keeps the limits.
      FinishContinuousMove(ContinuousPath(robot, lattice.CommandOf(k)), lattice.CommandOf(k), &robot);
      for (int next : lattice.ControlsAfter(StateLattice::PoseOf(robot)))
        EXPECT_EQ(ContinuousCommandProblem(robot, lattice.CommandOf(next)), "");
    }
    EXPECT_TRUE(wait);
  }
}

// A corridor 24 x 9: the robot drives right along y = 4.5, and a disk of
// radius 1.5 bounces up and down across its path at x = 8.5, coming down
// just when a robot at full speed would be there. Waiting, or slowing, lets
// it pass; at either end of its travel a gap of 1 is left.
std::string CrossingWorld(const std::string& model) {
  return "name: crossing\nseed: 1\nmax_ticks: 80\narena: {width: 24, height: 9}\n"
         "robot: {model: " + model + ", start: [1, 4], goal: [20, 4], max_speed: 1, max_accel: 0.5, radius: 0.5}\n"
         "obstacles: {list: [{position: [8.5, 7.4], velocity: [0, -0.5], radius: 1.5}]}\n"
         "physics: {substeps: 4}\n"
         "planners:\n  O: {type: oracle}\n  C: {type: predictive, margin: 0.2}\n"
         "  A: {type: astar, sensing_radius: 0.001}\n";
}

TEST(StateLatticeTest, OracleReachesTheGoalWhereAKnownPlanExists) {
  for (const std::string model : {"holonomic", "unicycle"}) {
    const WorldDef w = LoadWorldFromString(CrossingWorld(model), "crossing.yaml");
    const RunRecord a = SimulateRun(w, w.planners[2], 0);
    const RunRecord o = SimulateRun(w, w.planners[0], 0);
    const RunRecord c = SimulateRun(w, w.planners[1], 0);
    EXPECT_EQ(o.outcome, Outcome::kReached) << model << " " << o.message;
    EXPECT_EQ(c.outcome, Outcome::kReached) << model << " " << c.message;
    // Not a trivial world: blind A drives into the disk.
    EXPECT_EQ(a.outcome, Outcome::kCrashed) << model;
    EXPECT_GE(o.ticks, 19) << model;
  }
}

// At the far ends of the limits the loader accepts (a robot 1000 times
// faster than its acceleration; a unicycle that may change its turn rate by
// 1e-6 a tick, or turn half a turn a tick) the lattice stays at most a few
// hundred controls, every one keeping the limits after its predecessors,
// and C and O still cross a small empty arena: the goal lies straight
// ahead, which needs no turn.
TEST(StateLatticeTest, ExtremeLimitsKeepTheLatticeSmall) {
  for (const std::string model : {"holonomic", "unicycle"}) {
    for (const std::string limits : {"max_speed: 10, max_accel: 0.01", "max_speed: 0.1, max_accel: 20"}) {
      for (const std::string turning : {"max_omega: 3.141592653589793, max_alpha: 0.000001",
                                        "max_omega: 3.141592653589793, max_alpha: 6.283185307179586"}) {
        const std::string label = model + " " + limits + " " + turning;
        std::string text = "name: extreme\nseed: 1\nmax_ticks: 400\narena: {width: 6, height: 3}\n"
                           "robot: {model: " + model + ", start: [0, 1], goal: [5, 1], radius: 0.4, " + limits;
        if (model == "unicycle") text += ", " + turning + ", heading: 0";
        text += "}\nobstacles: {count: 0}\nplanners:\n  C: {type: predictive}\n  O: {type: oracle}\n";
        const WorldDef w = LoadWorldFromString(text, "extreme.yaml");
        const StateLattice lattice(w, LatticeOptions{});
        EXPECT_LE(lattice.control_count(), 256) << label;
        RobotState rest;
        rest.kinematics = w.robot.kinematics;
        for (int next : lattice.ControlsAfter(StateLattice::PoseOf(rest)))
          EXPECT_EQ(ContinuousCommandProblem(rest, lattice.CommandOf(next)), "") << label;
        for (const PlannerDef& def : w.planners) {
          const RunRecord record = SimulateRun(w, def, 0);
          EXPECT_EQ(record.outcome, Outcome::kReached) << label << " " << def.name << " " << record.message;
        }
        if (model == "holonomic") break;  // the turning keys are the unicycle's
      }
    }
  }
}

// C's `expansions` bounds what a tick's two searches expand together (the
// budget that bounds its worst tick), and its default leaves Table IV's
// unicycle room for more in some tick.
TEST(StateLatticeTest, PredictiveExpansionsBoundEveryTick) {
  WorldDef w = LoadWorld(DYNAV_SOURCE_DIR "/worlds/kinematics/table4-unicycle.yaml");
  for (PlannerDef& def : w.planners) {
    if (def.type != "predictive") continue;
    for (const int budget : {100, 3000}) {
      def.MutableParams<PredictiveParams>().expansions = budget;
      int most = 0;
      for (int run = 0; run < 3; ++run) {
        Simulation sim(w, def, run);
        std::unique_ptr<Planner> planner = CreatePlanner(def);
        planner->StartRun(sim.run_context());
        CostLayer cost(sim.grid().size());
        while (!sim.done()) {
          const PlanOutput plan = planner->Plan(sim.grid(), sim.robot(), sim.sensed(), sim.goal(), &cost);
          ASSERT_TRUE(plan.diagnostics.search.has_value());
          most = std::max(most, plan.diagnostics.search->expanded);
          sim.Step(plan.command);
        }
      }
      EXPECT_LE(most, budget);
      if (budget == 100) EXPECT_EQ(most, 100);  // the budget binds
      if (budget == 3000) EXPECT_GT(most, 100);
    }
  }
}

}  // namespace
}  // namespace dynav
