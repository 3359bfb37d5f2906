// Obstacles that are agents (issue 24): the crowd keys and their errors, the
// scenarios' geometry, agents arriving, the pairing guarantee with and
// without sees_robot, and the paper worlds' runs.csv unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/planner.h"
#include "dynav/simulation.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"
#include "report/report_files.h"
#include "report/sha256.h"
#include "sim/crowd_figures.h"
#include "sim/crowd_placement.h"
#include "sim/obstacle_course.h"

namespace dynav {
namespace {


const char kCircle[] = R"(name: c
arena: {width: 21, height: 21}
robot: {start: [10, 6], goal: [10, 14], radius: 0.3}
obstacles:
  behaviour: orca
  count: 5
  radius: 0.3
  max_speed: 1
  spawn_clearance: 0.5
  crowd:
    scenario: circle-crossing
    placement: random
    radius: 4
    centre: [10.5, 10.5]
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    LoadWorldFromString(yaml, "w.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CrowdKeys, AreReadWithTheirDefaults) {
  const WorldDef w = LoadWorldFromString(kCircle, "w.yaml");
  const ObstaclesDef& o = w.obstacles;
  EXPECT_EQ(o.behaviour, ObstacleBehaviour::kOrca);
  EXPECT_EQ(o.crowd.scenario, CrowdScenario::kCircleCrossing);
  EXPECT_EQ(o.crowd.placement, CrowdPlacement::kRandom);
  EXPECT_EQ(o.crowd.radius, 4.0);
  EXPECT_TRUE(o.crowd.has_centre);
  EXPECT_EQ(o.crowd.on_arrival, ArrivalRule::kStop);
  EXPECT_FALSE(o.crowd.sees_robot);
  EXPECT_EQ(o.crowd.orca.time_horizon, 10.0);
  EXPECT_EQ(o.crowd.personal_distance, 0.2);
  // A ballistic world is what it was.
  EXPECT_EQ(LoadWorldFromString("name: b\n", "b.yaml").obstacles.behaviour, ObstacleBehaviour::kBallistic);
}

TEST(CrowdKeys, WrittenAndReadBack) {
  const std::string listed = R"(name: l
arena: {width: 30, height: 30}
robot: {start: [1, 1], goal: [28, 28]}
obstacles:
  behaviour: social-force
  radius: 0.5
  max_speed: 1.5
  crowd:
    agents: [{start: [5, 5], goal: [25, 25]}, {start: [25, 5], goal: [5, 25], radius: 0.4}]
    on_arrival: new-goal
    sees_robot: true
    social_force: {tau: 0.4, V0: 3}
)";
  for (const std::string& text : {std::string(kCircle), listed}) {
    const WorldDef w = LoadWorldFromString(text, "w.yaml");
    const std::string written = FormatWorldYaml(w);
    const WorldDef again = LoadWorldFromString(written, "again.yaml");
    EXPECT_EQ(FormatWorldYaml(again), written);
    EXPECT_EQ(again.obstacles.behaviour, w.obstacles.behaviour);
    EXPECT_EQ(again.obstacles.AgentCount(), w.obstacles.AgentCount());
  }
  const WorldDef w = LoadWorldFromString(listed, "w.yaml");
  ASSERT_EQ(w.obstacles.crowd.agents.size(), 2u);
  EXPECT_EQ(w.obstacles.crowd.agents[1].radius, 0.4);
  EXPECT_EQ(w.obstacles.crowd.agents[0].radius, 0.5);
  EXPECT_EQ(w.obstacles.crowd.social_force.V0, 3.0);
  EXPECT_TRUE(w.obstacles.crowd.sees_robot);
}

TEST(CrowdKeys, ErrorsPointAtTheirKeys) {
  EXPECT_EQ(ErrorOf("obstacles:\n  crowd: {radius: 3}\n"),
            "w.yaml:2:3: error: obstacles.crowd applies to obstacles.behaviour orca or social-force "
            "only, and the behaviour is ballistic");
  EXPECT_NE(ErrorOf("obstacles:\n  behaviour: walking\n").find("w.yaml:2:14: error: obstacles.behaviour"),
            std::string::npos);
  EXPECT_NE(ErrorOf("obstacles:\n  behaviour: orca\n  list: []\n").find("w.yaml:3:3: error: obstacles.list lists"),
            std::string::npos);
  EXPECT_NE(ErrorOf("obstacles:\n  behaviour: orca\n  speed: uniform\n").find("w.yaml:3:3: error:"), std::string::npos);
  std::string e = ErrorOf(std::string(kCircle) + "    on_arrival: vanish\n");
  EXPECT_EQ(e.rfind("w.yaml:15:17: error: obstacles.crowd.on_arrival", 0), 0u) << e;
  e = ErrorOf(std::string(kCircle) + "    preferred_speed: 2\n");
  EXPECT_EQ(e.rfind("w.yaml:15:22: error: obstacles.crowd.preferred_speed: the preferred speed 2 exceeds", 0), 0u) << e;
  e = ErrorOf(std::string(kCircle) + "    social_force: {tau: 1}\n");
  EXPECT_NE(e.find("w.yaml:15:5: error:"), std::string::npos) << e;
  EXPECT_NE(e.find("applies to obstacles.behaviour social-force only"), std::string::npos) << e;
  e = ErrorOf(std::string(kCircle) + "    orca: {max_neighbors: 0}\n");
  EXPECT_EQ(e.rfind("w.yaml:15:27: error: obstacles.crowd.orca.max_neighbors", 0), 0u) << e;
  // The circle must lie in the arena.
  e = ErrorOf("arena: {width: 21, height: 21}\nrobot: {start: [1, 1], goal: [2, 2]}\nobstacles:\n"
              "  behaviour: orca\n  crowd: {radius: 10}\n");
  EXPECT_EQ(e.rfind("w.yaml:5:19: error: obstacles.crowd.radius: the circle of radius 10", 0), 0u) << e;
  // Evenly spaced agents must not overlap.
  e = ErrorOf("obstacles:\n  behaviour: orca\n  count: 40\n  radius: 1\n  crowd: {radius: 10, placement: even}\n");
  EXPECT_NE(e.find("40 agents of radius 1 evenly spaced on a circle of radius 10 overlap"), std::string::npos) << e;
  // Listed agents exclude count, and must fit.
  e = ErrorOf("obstacles:\n  behaviour: orca\n  count: 2\n  crowd: {agents: [{start: [5, 5], goal: [9, 9]}]}\n");
  EXPECT_EQ(e.rfind("w.yaml:3:3: error: obstacles.count and obstacles.crowd.agents exclude", 0), 0u) << e;
  e = ErrorOf("obstacles:\n  behaviour: orca\n  crowd: {agents: [{start: [5, 5], goal: [99.5, 9]}]}\n");
  EXPECT_EQ(e.rfind("w.yaml:3:20: error: obstacles.crowd.agents[0]: the goal disk", 0), 0u) << e;
  e = ErrorOf("obstacles:\n  behaviour: orca\n  crowd: {placement: even, scenario: square-crossing}\n");
  EXPECT_NE(e.find("applies to scenario circle-crossing only"), std::string::npos) << e;
  // The oracle is not available when agents see the robot.
  e = ErrorOf(std::string(kCircle) + "    sees_robot: true\nplanners:\n  A: {type: astar}\n  O: {type: oracle}\n");
  EXPECT_NE(e.find("w.yaml:18:3: error: planner O has type oracle, which is not available"),
            std::string::npos)
      << e;
  // Agents' speed against Box2D's clamp: their max_speed, not the energy bound.
  e = ErrorOf("physics: {substeps: 1}\nobstacles:\n  behaviour: orca\n  max_speed: 2\n  crowd: {preferred_speed: 1}\n");
  EXPECT_NE(e.find("agents at max_speed 2 would reach Box2D's clamp"), std::string::npos) << e;
  EXPECT_EQ(ErrorOf("physics: {substeps: 1}\nobstacles:\n  behaviour: orca\n  count: 100\n  radius: 0.5\n"
                    "  max_speed: 1.5\n  crowd: {radius: 30}\n"),
            "no error");
}

TEST(CrowdPlacement, EvenCircleIsAntipodalAndEvenlySpaced) {
  WorldDef w = LoadWorldFromString("arena: {width: 440, height: 440}\nrobot: {start: [2, 2], goal: [437, 437]}\n"
                                   "obstacles:\n  behaviour: orca\n  count: 250\n  radius: 1.5\n  max_speed: 2\n"
                                   "  crowd: {radius: 200, centre: [220, 220], placement: even}\n",
                                   "w.yaml");
  for (int run = 0; run < 3; ++run) {
    const std::vector<AgentSpec> agents = PlaceAgents(w, run);
    ASSERT_EQ(agents.size(), 250u);
    const Vec2 centre(220, 220);
    const double first = std::atan2(agents[0].start.y() - 220, agents[0].start.x() - 220);
    for (size_t i = 0; i < agents.size(); ++i) {
      const AgentSpec& a = agents[i];
      EXPECT_NEAR((a.start - centre).norm(), 200.0, 1e-9);
      EXPECT_NEAR((a.start + a.goal - 2 * centre).norm(), 0.0, 1e-9) << "goal antipodal";
      const double angle = std::atan2(a.start.y() - 220, a.start.x() - 220);
      const double step = std::remainder(angle - first - 2 * M_PI * i / 250, 2 * M_PI);
      EXPECT_NEAR(step, 0.0, 1e-9) << i;
      EXPECT_EQ(a.radius, 1.5);
    }
  }
  // The same run places the same agents.
  EXPECT_EQ(PlaceAgents(w, 1)[7].start, PlaceAgents(w, 1)[7].start);
}

TEST(CrowdPlacement, RandomCircleAndSquareKeepTheirRules) {
  const WorldDef w = LoadWorldFromString(kCircle, "w.yaml");
  const Vec2 centre(10.5, 10.5);
  const Vec2 start = CellCentre(w.robot.start), goal = CellCentre(w.robot.goal);
  for (int run = 0; run < 50; ++run) {
    const std::vector<AgentSpec> agents = PlaceAgents(w, run);
    ASSERT_EQ(agents.size(), 5u);
    for (size_t i = 0; i < agents.size(); ++i) {
      const AgentSpec& a = agents[i];
      EXPECT_NEAR((a.start + a.goal - 2 * centre).norm(), 0.0, 1e-12);
      // Jitter of up to half the preferred speed along each axis.
      EXPECT_LE(std::abs((a.start - centre).norm() - 4.0), 0.5 * std::sqrt(2.0) + 1e-12);
      for (const Vec2& p : {a.start, a.goal}) {
        EXPECT_GE((p - start).norm(), 0.8 - 1e-12);
        EXPECT_GE((p - goal).norm(), 0.8 - 1e-12);
      }
      for (size_t j = 0; j < i; ++j) EXPECT_GE((a.start - agents[j].start).norm(), 0.8 - 1e-12);
    }
  }
  WorldDef square = LoadWorldFromString(
      "arena: {width: 21, height: 21}\nrobot: {start: [10, 4], goal: [10, 16], radius: 0.3}\nobstacles:\n"
      "  behaviour: orca\n  count: 20\n  radius: 0.3\n  spawn_clearance: 0.5\n"
      "  crowd: {scenario: square-crossing, radius: 5, centre: [10.5, 10.5]}\n",
      "s.yaml");
  for (int run = 0; run < 20; ++run)
    for (const AgentSpec& a : PlaceAgents(square, run)) {
      EXPECT_LE((a.start.x() - 10.5) * (a.goal.x() - 10.5), 0.0) << "start and goal on opposite sides";
      for (const Vec2& p : {a.start, a.goal}) {
        EXPECT_LE(std::abs(p.x() - 10.5), 5.0);
        EXPECT_LE(std::abs(p.y() - 10.5), 5.0);
      }
    }
}

TEST(CrowdSteering, AgentsArriveWithBothBehaviours) {
  for (const char* behaviour : {"orca", "social-force"}) {
    SCOPED_TRACE(behaviour);
    std::string text = kCircle;
    text.replace(text.find("orca"), 4, behaviour);
    const WorldDef w = LoadWorldFromString(text, "w.yaml");
    for (int run = 0; run < 5; ++run) {
      const CrowdFigures f = MeasureCrowd(w, run);
      EXPECT_EQ(f.arrived, 5);
      EXPECT_GT(f.completion_time, 7.0);   // a diameter of 8 at speed 1, less the arrival distance
      EXPECT_LT(f.completion_time, 40.0);
      EXPECT_GT(f.mean_path_length, 7.0);
      if (std::string(behaviour) == "orca") EXPECT_GT(f.min_separation, -0.01);
    }
  }
}

TEST(CrowdSteering, StoppedAgentsStayAndNewGoalsTurnBack) {
  const std::string two = R"(arena: {width: 30, height: 30}
robot: {start: [1, 1], goal: [28, 1]}
obstacles:
  behaviour: orca
  radius: 0.5
  crowd:
    agents: [{start: [5, 15], goal: [15, 15]}]
)";
  WorldDef stop = LoadWorldFromString(two, "w.yaml");
  ObstacleCourse course(stop, 0);
  std::vector<ObstacleState> s;
  course.StatesAt(4 * 30, &s);
  EXPECT_NEAR((s[0].position - Vec2(15, 15)).norm(), 0.0, 0.5);
  ASSERT_GE(course.crowd()->stats().arrival_boundary[0], 0);
  WorldDef back = LoadWorldFromString(two + "    on_arrival: new-goal\n", "w.yaml");
  ObstacleCourse again(back, 0);
  again.StatesAt(4 * 14, &s);
  EXPECT_LT(s[0].velocity.x(), 0.0) << "heading back to its start";
}

// One agent on its way from (5, y0) to (26, y0) past a robot of radius 0.5
// standing at `robot`, in a 60 x 30 arena whose walls stay out of reach:
// ORCA's half-plane of a wall, n . v >= -(d - r) / tau_obst with tau_obst
// 10, holds the agent below speed 1 only within 10.5 of it (in a 30-wide
// arena it slowed the agent from x = 19.5 on), and social force's walls
// reach 6.5. Its centre at every step boundary of `ticks` ticks, the course
// told each tick where the robot stands, as the tick loop tells it.
std::vector<Vec2> AgentPast(const char* behaviour, bool sees_robot, double y0, const Vec2& robot, int ticks) {
  const std::string y = std::to_string(y0);
  const WorldDef w = LoadWorldFromString(std::string("arena: {width: 60, height: 30}\n"
                                                     "robot: {start: [1, 1], goal: [28, 1]}\n"
                                                     "obstacles:\n  behaviour: ") +
                                             behaviour + "\n  radius: 0.5\n  max_speed: 1\n  crowd:\n"
                                             "    sees_robot: " + (sees_robot ? "true" : "false") + "\n"
                                             "    agents: [{start: [5, " + y + "], goal: [26, " + y + "]}]\n",
                                         "w.yaml");
  ObstacleCourse course(w, 0);
  std::vector<Vec2> path;
  std::vector<ObstacleState> s;
  for (int t = 0; t < ticks; ++t) {
    course.SetRobotMotion(t, robot, Vec2::Zero(), 0.5);
    for (int k = t == 0 ? 0 : 1; k <= 4; ++k) {
      course.StatesAt(4 * t + k, &s);
      path.push_back(s[0].position);
    }
  }
  return path;
}

double ClosestApproach(const std::vector<Vec2>& path, const Vec2& to, Vec2* where = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& p : path)
    if ((p - to).norm() < best) {
      best = (p - to).norm();
      if (where != nullptr) *where = p;
    }
  return best;
}

// sees_robot false: the robot is not there for the agent. Worked by hand:
// ORCA with no neighbour and no wall in reach takes v_pref = (1, 0) from the
// first step, so after k steps of 0.25 it is at x = 5 + k / 4; social force
// from rest with tau 0.5 has v_k = v_{k-1} + (1 - v_{k-1}) / 0.5 * 0.25, so
// v_k = 1 - 2^-k and x = 5 + (k - 1 + 2^-k) / 4. Both keep y = 15.1 and so
// run through the robot's disk at (15.5, 15.5): their centres come within
// 0.4 of its centre (x = 15.5 at k = 42 for ORCA, and within 2^-43 / 4 of
// it at k = 43 for social force), where touching is 1.
TEST(CrowdSeesRobot, AnInvisibleRobotIsPassedThroughOnTheStraightLine) {
  const Vec2 robot(15.5, 15.5);
  for (const char* behaviour : {"orca", "social-force"}) {
    SCOPED_TRACE(behaviour);
    const bool orca = std::string(behaviour) == "orca";
    const std::vector<Vec2> path = AgentPast(behaviour, false, 15.1, robot, 18);
    for (size_t k = 0; k < path.size(); ++k) {
      const double steps = static_cast<double>(k);
      const double x = orca ? 5 + steps / 4 : 5 + (steps - 1 + std::pow(2.0, -steps)) / 4;
      EXPECT_NEAR(path[k].x(), x, 1e-4) << "step " << k;
      EXPECT_NEAR(path[k].y(), 15.1, 1e-5) << "step " << k;
    }
    EXPECT_NEAR(ClosestApproach(path, robot), 0.4, 1e-4);
    // Where the robot stands changes nothing, bit for bit.
    EXPECT_EQ(path, AgentPast(behaviour, false, 15.1, Vec2(1.5, 1.5), 18));
  }
}

// sees_robot true, the same agent. ORCA treats the robot as a passive
// neighbour and takes the whole avoidance, so the agent keeps the disks
// apart (within the discretisation of a 0.25 step) and goes round on its
// own side, below the robot (it comes from 0.4 below its centre), then on to
// its goal. Social force: the standing robot's ellipse is a circle, so the
// push points from the robot's centre to the agent's, with a downward part
// from the start (the agent is 0.4 below); at contact it is V0 / sigma = 7
// units per tick squared while the driving term is at most (v0 + |v|) / tau
// = 4, so the agent cannot be held against the robot: it is turned away
// below, and expected to pass without touching (a gap at closest approach
// of a few tenths: the push at a gap of 0.3 is still 7 / e = 2.6).
TEST(CrowdSeesRobot, AgentsThatSeeTheRobotGoRoundIt) {
  const Vec2 robot(15.5, 15.5);
  for (const char* behaviour : {"orca", "social-force"}) {
    SCOPED_TRACE(behaviour);
    const std::vector<Vec2> path = AgentPast(behaviour, true, 15.1, robot, 60);
    Vec2 closest;
    const double approach = ClosestApproach(path, robot, &closest);
    EXPECT_GT(approach, 1.0 - 0.01) << "the disks stay apart";
    EXPECT_LT(closest.y(), 15.1) << "it passes below, further from the robot than its straight line";
    double lowest = 15.1;
    for (const Vec2& p : path) lowest = std::min(lowest, p.y());
    EXPECT_LT(lowest, 15.5 - 0.9) << "it went round the robot's disk, not through it";
    EXPECT_NEAR((path.back() - Vec2(26, 15.1)).norm(), 0.0, 0.5) << "and it arrives";
  }
}

// Exactly head-on ORCA's nearest way out of the robot's velocity obstacle is
// its cutoff arc straight ahead (docs/MODEL.md, "orca"), so by symmetry the
// agent slows on its line, y = 15.5, and stops short of the standing robot:
// its centre never passes x = 15.5 - 1.
TEST(CrowdSeesRobot, AnOrcaAgentHeadOnStopsShortOfTheRobot) {
  const std::vector<Vec2> path = AgentPast("orca", true, 15.5, Vec2(15.5, 15.5), 60);
  for (const Vec2& p : path) {
    EXPECT_NEAR(p.y(), 15.5, 1e-5);
    EXPECT_LE(p.x(), 14.5 + 0.01);
  }
  EXPECT_GT(path.back().x(), 14.0) << "it came close and waits there";
}

// Obstacle samples of one planner's run, tick by tick.
class SampleLog : public RunObserver {
 public:
  void OnTick(const TickView& view) override {
    for (const BodySample& b : *view.samples)
      if (!b.is_robot) positions.push_back(b.position);
  }
  std::vector<Vec2> positions;
};

std::vector<Vec2> ObstacleSamples(const WorldDef& w, const std::string& planner_name, int run) {
  const PlannerDef* def = nullptr;
  for (const PlannerDef& p : w.planners)
    if (p.name == planner_name) def = &p;
  std::unique_ptr<Planner> planner = CreatePlanner(*def);
  SampleLog log;
  SimulateRun(w, *def, planner.get(), run, &log);
  return log.positions;
}

TEST(CrowdPairing, AnInvisibleRobotMeetsTheSameCrowdWhateverItsPlanner) {
  const std::string planners = "planners:\n  A: {type: astar}\n  W: {type: orca}\n  F: {type: social-force}\n";
  const WorldDef w = LoadWorldFromString(std::string(kCircle) + planners, "w.yaml");
  for (int run = 0; run < 5; ++run) {
    const std::vector<Vec2> a = ObstacleSamples(w, "A", run);
    for (const char* other : {"W", "F"}) {
      const std::vector<Vec2> b = ObstacleSamples(w, other, run);
      const size_t n = std::min(a.size(), b.size());
      ASSERT_GT(n, 0u);
      for (size_t i = 0; i < n; ++i) ASSERT_EQ(a[i], b[i]) << other << " run " << run << " sample " << i;
    }
  }
  // With sees_robot the agents react: some run's crowd differs between planners.
  const WorldDef seen = LoadWorldFromString(std::string(kCircle) + "    sees_robot: true\n" + planners, "w.yaml");
  bool differs = false;
  for (int run = 0; run < 5 && !differs; ++run) {
    const std::vector<Vec2> a = ObstacleSamples(seen, "A", run), b = ObstacleSamples(seen, "F", run);
    for (size_t i = 0; i < std::min(a.size(), b.size()) && !differs; ++i) differs = a[i] != b[i];
  }
  EXPECT_TRUE(differs);
}

// The paper worlds' runs.csv, runs 0-4, as main wrote them before crowds
// (sha256 of the rows of runs 0-4 of `dynav paper --runs 200`).
TEST(CrowdPairing, PaperWorldsRunsCsvUnchanged) {
  const std::pair<const char*, const char*> worlds[] = {
      {"table1-sparse", "9aedf3071627ea0b92a9716350b0952c6ca4bfd506788bac67f56b975958c2eb"},
      {"table2-fast-obstacles", "8bdb06892f4c9aa0dc9a52aa68f4487c7c0339bb6b0948cc46af27c5a3f96592"},
      {"table3-fast-robot", "d49fa9b8141235c7d05f90d64cd4105dfbdac57e2b1b491bbd6e45c5a3f25d68"},
      {"table4-dense", "1b427357b2ff61ab88c134e0fcc8e1a54940cc6d0d8e52de6c2e09fa07748815"}};
  for (const auto& [name, digest] : worlds) {
    const WorldDef w = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/worlds/paper/" + name + ".yaml");
    BatchOptions options;
    options.runs = 5;
    options.jobs = 2;
    const BatchResult result = RunBatch(w, options);
    EXPECT_EQ(Sha256Hex(FormatRunsCsv(result.records, CounterNames(w))), digest) << name;
  }
}

}  // namespace
}  // namespace dynav
