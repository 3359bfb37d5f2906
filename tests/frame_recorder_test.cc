#include "dynav/frame_recorder.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "dynav/world_loader.h"
#include "sim_fixtures.h"
#include "plan/apf_planner.h"

namespace dynav {
namespace {

TEST(FrameRecorderTest, CrashFrameShowsTheDisksTouching) {
  // The analytic head-on scene of simulation_test: contact at t = 14.15.
  const WorldDef world = testing::CorridorScene(Vec2(40.8, 50.5), Vec2(-1, 0));
  std::vector<FrameSnapshot> frames;
  FrameRecorder recorder(world, world.planners[0], 0, 5, [&](const FrameSnapshot& f) { frames.push_back(f); });
  const RunRecord record = SimulateRun(world, world.planners[0], 0, &recorder);
  ASSERT_EQ(record.outcome, Outcome::kCrashed);
  ASSERT_EQ(frames.size(), 3u + 1u);  // ticks 0, 5, 10 and the final frame
  EXPECT_EQ(frames[1].tick, 5);
  EXPECT_EQ(frames[1].outcome, "running");
  const FrameSnapshot& last = frames.back();
  EXPECT_EQ(last.outcome, "crashed");
  EXPECT_EQ(last.tick, record.iterations);
  // At the first contact the centres are exactly r_r + r_o apart.
  EXPECT_NEAR((last.robot_position - last.obstacles[0].position).norm(), 2.0, 1e-4);
  EXPECT_NEAR(last.robot_position.x(), 10.5 + 14.15, 1e-4);
  EXPECT_EQ(last.robot_path.front(), CellCentre(world.robot.start));
  EXPECT_EQ(last.robot_path.back(), last.robot_position);
  EXPECT_EQ(last.obstacles[0].trail.size(), 15u);  // one centre per tick so far
}

TEST(FrameRecorderTest, ContinuousRobotsFramesCarryTheHeadingGridOnesNone) {
  const WorldDef grid = testing::OpenArena(2);
  EXPECT_FALSE(StartingFrame(grid, grid.planners[0], 0).robot_heading_shown);
  const WorldDef w = LoadWorldFromString(
      "name: k\nseed: 3\nmax_ticks: 60\narena: {width: 20, height: 20}\n"
      "robot: {model: unicycle, start: [5, 5], goal: [15, 15], heading: 3}\nobstacles: {count: 0}\n"
      "planners:\n  A: {type: astar}\n",
      "k.yaml");
  std::vector<FrameSnapshot> frames;
  FrameRecorder recorder(w, w.planners[0], 0, 1, [&](const FrameSnapshot& f) { frames.push_back(f); });
  const RunRecord record = SimulateRun(w, w.planners[0], 0, &recorder);
  ASSERT_EQ(record.outcome, Outcome::kReached);
  ASSERT_GE(frames.size(), 3u);
  // The start heading, then each tick's start: the robot's own heading.
  EXPECT_TRUE(StartingFrame(w, w.planners[0], 0).robot_heading_shown);
  EXPECT_EQ(StartingFrame(w, w.planners[0], 0).robot_heading, 3.0);
  for (const FrameSnapshot& f : frames) EXPECT_TRUE(f.robot_heading_shown);
  EXPECT_NEAR(frames[0].robot_heading, 3.0, 1e-12);
  // The final frame's heading is the robot's at the goal: its last chord
  // (a substep's) lies along the mean of the headings at its ends, so within
  // half a substep's turn of it.
  const FrameSnapshot& last = frames.back();
  const Vec2 chord = last.robot_path.back() - last.robot_path[last.robot_path.size() - 2];
  EXPECT_LE(std::abs(WrapAngle(last.robot_heading - std::atan2(chord.y(), chord.x()))),
            w.robot.kinematics.max_omega / w.physics.substeps / 2 + 1e-9);
}

TEST(FrameRecorderTest, ReachedFrameEndsOnTheGoalWithTheWholePath) {
  const WorldDef world = testing::OpenArena(2);
  std::vector<FrameSnapshot> frames;
  FrameRecorder recorder(world, world.planners[1], 0, 0, [&](const FrameSnapshot& f) { frames.push_back(f); });
  const RunRecord record = SimulateRun(world, world.planners[1], 0, &recorder);
  ASSERT_EQ(frames.size(), 1u);  // every = 0: only the final frame
  const FrameSnapshot& last = frames.back();
  EXPECT_EQ(last.outcome, "reached");
  EXPECT_EQ(last.scope_radius, 2);
  EXPECT_EQ(static_cast<int>(last.robot_path.size()), record.moves + 1);
  EXPECT_EQ(last.robot_position, last.robot_path.back());
  EXPECT_EQ(last.robot_position, CellCentre(Cell{97, 97}));  // 48 moves of (2, 2)
}

// A frame carries the planner's own overlays by label, whatever they show;
// the final frame keeps the labels (for the legend) and drops the shapes.
TEST(FrameRecorderTest, FramesCarryThePlannersOwnOverlays) {
  WorldDef world = testing::OpenArena(1);
  PlannerDef c;
  c.name = "C";
  c.type = "predictive";
  world.planners.push_back(c);
  const std::map<std::string, std::vector<std::string>> labels = {
      {"astar", {}}, {"astar-apf", {"repulsion", "on course"}}, {"predictive", {"predicted"}}};
  for (const PlannerDef& planner : world.planners) {
    SCOPED_TRACE(planner.name);
    std::vector<FrameSnapshot> frames;
    FrameRecorder recorder(world, planner, 0, 1, [&](const FrameSnapshot& f) { frames.push_back(f); });
    SimulateRun(world, planner, 0, &recorder);
    ASSERT_GE(frames.size(), 2u);
    for (const FrameSnapshot& frame : frames) {
      std::vector<std::string> names;
      for (const Overlay& overlay : frame.overlays) names.push_back(overlay.label);
      EXPECT_EQ(names, labels.at(planner.type));
    }
    for (const Overlay& overlay : frames.back().overlays)
      EXPECT_TRUE(overlay.cells.empty() && overlay.paths.empty() && overlay.disks.empty());
  }
}

// A crowd agent's frame carries its goal: the listed goal until it arrives,
// and under on_arrival new-goal its start after that (it is 10 from its goal
// at speed 1, so it arrives within one radius after 9.5 ticks).
TEST(FrameRecorderTest, CrowdFramesCarryEachAgentsGoalNow) {
  const std::string yaml = R"(arena: {width: 30, height: 30}
robot: {start: [1, 1], goal: [28, 28]}
obstacles:
  behaviour: orca
  radius: 0.5
  crowd:
    agents: [{start: [5, 15], goal: [15, 15]}]
    on_arrival: new-goal
planners:
  A: {type: astar}
)";
  const WorldDef world = LoadWorldFromString(yaml, "w.yaml");
  std::vector<FrameSnapshot> frames;
  FrameRecorder recorder(world, world.planners[0], 0, 1, [&](const FrameSnapshot& f) { frames.push_back(f); });
  SimulateRun(world, world.planners[0], 0, &recorder);
  ASSERT_GT(frames.size(), 12u);
  for (const FrameSnapshot& f : frames) ASSERT_EQ(f.obstacles.size(), 1u);
  EXPECT_TRUE(frames[5].obstacles[0].has_goal);
  EXPECT_EQ(frames[5].obstacles[0].goal, Vec2(15, 15));
  EXPECT_EQ(frames[12].obstacles[0].goal, Vec2(5, 15)) << "turned back to its start";
  // Ballistic obstacles have none.
  const WorldDef paper = testing::OpenArena(1);
  std::vector<FrameSnapshot> plain;
  FrameRecorder plain_recorder(paper, paper.planners[0], 0, 0, [&](const FrameSnapshot& f) { plain.push_back(f); });
  SimulateRun(paper, paper.planners[0], 0, &plain_recorder);
  for (const FrameObstacle& o : plain.back().obstacles) EXPECT_FALSE(o.has_goal);
}

// Current() between ticks (what Python's Env.render draws) is where the next
// tick starts: the frame OnTick hands out for that tick, obstacles, trails,
// agents' goals and robot alike. Before the first tick it places the
// obstacles as the run does (Box2D's float positions aside).
class CurrentChecker : public RunObserver {
 public:
  CurrentChecker(const WorldDef& world, const std::string& label)
      : label_(label), recorder_(world, world.planners[0], 0, 1, [this](const FrameSnapshot& f) { emitted_ = f; }) {
    current_ = recorder_.Current();
  }
  void OnTick(const TickView& view) override {
    recorder_.OnTick(view);
    const double tolerance = view.tick == 0 ? 1e-5 : 0.0;  // starts in doubles against Box2D's floats
    ASSERT_EQ(current_.obstacles.size(), emitted_.obstacles.size()) << label_;
    for (size_t i = 0; i < current_.obstacles.size(); ++i) {
      const FrameObstacle &now = current_.obstacles[i], &next = emitted_.obstacles[i];
      EXPECT_LE((now.position - next.position).norm(), tolerance) << label_ << " tick " << view.tick << " obstacle " << i;
      EXPECT_EQ(now.trail.size(), next.trail.size()) << label_ << " tick " << view.tick;
      EXPECT_EQ(now.has_goal, next.has_goal) << label_;
      EXPECT_EQ(now.goal, next.goal) << label_ << " tick " << view.tick;
    }
    EXPECT_LE((current_.robot_position - emitted_.robot_position).norm(), 1e-12) << label_ << " tick " << view.tick;
    EXPECT_NEAR(current_.robot_heading, emitted_.robot_heading, 1e-12) << label_;
    current_ = recorder_.Current();
    ++ticks;
  }
  int ticks = 0;

 private:
  std::string label_;
  FrameSnapshot current_, emitted_;
  FrameRecorder recorder_;
};

TEST(FrameRecorderTest, CurrentIsWhereTheNextTickStarts) {
  for (const char* file : {"worlds/crowd/circle-crossing-5.yaml", "worlds/kinematics/table1-unicycle.yaml",
                           "worlds/paper/table1-sparse.yaml"}) {
    const WorldDef world = LoadWorld(std::string(DYNAV_SOURCE_DIR) + "/" + file);
    CurrentChecker checker(world, file);
    SimulateRun(world, world.planners[0], 0, &checker);
    EXPECT_GT(checker.ticks, 3) << file;
  }
}

}  // namespace
}  // namespace dynav
