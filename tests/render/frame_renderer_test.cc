#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "dynav/frame_recorder.h"
#include "dynav/render.h"
#include "dynav/world_loader.h"
#include "example_frames.h"

namespace dynav {
namespace {

// A frame whose elements sit far enough apart that each one's centre pixel
// shows its own colour.
FrameSnapshot KnownFrame() {
  FrameSnapshot frame;
  frame.width = 40;
  frame.height = 40;
  frame.static_cells.assign(40 * 40, 0);
  frame.static_cells[30 * 40 + 5] = 1;  // cell (5, 30)
  FrameObstacle obstacle;
  obstacle.position = Vec2(30.0, 10.0);
  obstacle.radius = 1.5;
  obstacle.trail = {Vec2(34, 6), Vec2(33, 7), Vec2(32, 8)};
  frame.obstacles.push_back(obstacle);
  for (int i = 2; i < 15; ++i) frame.robot_path.push_back(Vec2(i + 0.5, i + 0.5));
  frame.robot_position = Vec2(15.5, 15.5);
  frame.robot_radius = 0.5;
  frame.start = Cell{2, 2};
  frame.goal = Cell{35, 35};
  frame.scope_radius = 2;
  frame.overlays = {Overlay{"repulsion", OverlayKind::kCells, {Cell{16, 16}, Cell{17, 16}}}};
  frame.planned_path = {Cell{15, 15}, Cell{15, 16}, Cell{15, 17}};
  frame.world_name = "known";
  frame.planner_name = "B";
  frame.run = 2;
  frame.tick = 17;
  frame.outcome = "crashed";
  return frame;
}

Rgba ColourAt(FrameRenderer& renderer, const FrameSnapshot& frame, const Image& image, Vec2 p) {
  const Pixel pixel = renderer.PixelAt(frame, p);
  return image.At(pixel.x, pixel.y);
}

::testing::AssertionResult Near(Rgba actual, Rgba expected, int tolerance) {
  const bool close = std::abs(actual.r - expected.r) <= tolerance &&
                     std::abs(actual.g - expected.g) <= tolerance &&
                     std::abs(actual.b - expected.b) <= tolerance && actual.a == expected.a;
  if (close) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "got (" << int(actual.r) << "," << int(actual.g) << "," << int(actual.b) << ","
         << int(actual.a) << "), want (" << int(expected.r) << "," << int(expected.g) << ","
         << int(expected.b) << "," << int(expected.a) << ")";
}

TEST(FrameRendererTest, ImageHasTheRequestedSquareSize) {
  FrameRenderer renderer(320);
  const Image image = renderer.Render(KnownFrame());
  EXPECT_EQ(renderer.size(), 320);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 320);
  EXPECT_EQ(image.pixels.size(), 320u * 320u * 4u);
}

TEST(FrameRendererTest, DefaultSizeIs800) {
  FrameRenderer renderer;
  EXPECT_EQ(renderer.Render(KnownFrame()).width, 800);
}

TEST(FrameRendererTest, ElementsHaveTheirExactColours) {
  FrameRenderer renderer(800);
  const FrameSnapshot frame = KnownFrame();
  const Image image = renderer.Render(frame);
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, frame.robot_position), kRobotColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, frame.obstacles[0].position), kObstacleColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, CellCentre(frame.goal)), kGoalColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, CellCentre(frame.start)), kStartColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, Vec2(5.5, 30.5)), kStaticCellColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, Vec2(25.5, 30.5)), kBackgroundColour, 0));
  // Repulsion is translucent green over the white arena.
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, Vec2(17.5, 16.5)),
                   BlendOver(kRepulsionColour, kBackgroundColour), 1));
}

TEST(FrameRendererTest, AContinuousRobotsHeadingIsANoseAndALine) {
  FrameRenderer renderer(800);
  FrameSnapshot frame;
  frame.width = 40;
  frame.height = 40;
  frame.robot_position = Vec2(15.5, 15.5);
  frame.robot_path = {frame.robot_position};
  frame.robot_radius = 1.0;
  frame.start = Cell{2, 2};
  frame.goal = Cell{35, 35};
  frame.outcome = "running";
  const double h = M_PI / 3;
  const Vec2 along(std::cos(h), std::sin(h)), side(-along.y(), along.x());
  const Vec2 c = frame.robot_position;
  // The grid robot: a plain disk.
  Image image = renderer.Render(frame);
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c), kRobotColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 1.5 * along), kBackgroundColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 0.5 * along), kRobotColour, 0));
  // Heading pi/3: the nose reaches 1.9 radii along it, the white line runs
  // from the centre to 0.85 radii; across and behind, the disk as before.
  frame.robot_heading_shown = true;
  frame.robot_heading = h;
  image = renderer.Render(frame);
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 1.5 * along), kRobotColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 1.8 * along), kRobotColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 2.1 * along), kBackgroundColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 0.5 * along), kBackgroundColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 0.5 * side), kRobotColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c - 0.5 * along), kRobotColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c - 1.5 * along), kBackgroundColour, 0));
  EXPECT_TRUE(Near(ColourAt(renderer, frame, image, c + 1.3 * side), kBackgroundColour, 0));
}

TEST(FrameRendererTest, GridBorderAndScopeAreDrawn) {
  FrameRenderer renderer(800);
  const FrameSnapshot frame = KnownFrame();
  const Image image = renderer.Render(frame);
  // A grid line runs along x = 25 (between two empty cells).
  const Pixel on_line = renderer.PixelAt(frame, Vec2(25.0, 30.5));
  EXPECT_TRUE(Near(image.At(on_line.x, on_line.y), kGridColour, 0));
  // The wall lies just outside the arena's left edge.
  const Pixel left_edge = renderer.PixelAt(frame, Vec2(0.0, 20.5));
  EXPECT_TRUE(Near(image.At(left_edge.x - 1, left_edge.y), kWallColour, 0));
  // The scope's outline passes through the corner of cell (13, 13).
  const Pixel corner = renderer.PixelAt(frame, Vec2(13.0, 15.5));
  EXPECT_TRUE(Near(image.At(corner.x, corner.y), kScopeColour, 0));
}

TEST(FrameRendererTest, OutcomeIsWrittenInItsColour) {
  FrameRenderer renderer(800);
  const Image image = renderer.Render(KnownFrame());
  int crashed_pixels = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 400; x < 800; ++x) crashed_pixels += image.At(x, y) == kCrashedColour;
  }
  EXPECT_GT(crashed_pixels, 20);
}

// The legend names the planner's own overlays by their labels, empty ones
// too (B's shading on a tick it shades nothing), and none for a planner
// without overlays; the final frame says that the obstacles are drawn where
// the run ended.
TEST(FrameRendererTest, LegendNamesThePlannersOverlays) {
  auto has = [](const std::vector<std::string>& labels, const std::string& label) {
    return std::find(labels.begin(), labels.end(), label) != labels.end();
  };
  FrameSnapshot a = KnownFrame();
  a.overlays.clear();
  a.outcome = "running";
  EXPECT_FALSE(has(FrameLegend(a), "repulsion"));
  EXPECT_FALSE(has(FrameLegend(a), "predicted"));
  EXPECT_TRUE(has(FrameLegend(a), "obstacle + trail"));

  FrameSnapshot b = a;
  b.overlays = {Overlay{"repulsion", OverlayKind::kCells}, Overlay{"on course", OverlayKind::kDisks}};
  const std::vector<std::string> legend_b = FrameLegend(b);
  ASSERT_GE(legend_b.size(), 2u);
  EXPECT_EQ(legend_b[legend_b.size() - 2], "repulsion");
  EXPECT_EQ(legend_b.back(), "on course");

  FrameSnapshot c = a;
  c.overlays = {Overlay{"predicted", OverlayKind::kPaths}};
  c.outcome = "reached";
  const std::vector<std::string> final_c = FrameLegend(c);
  EXPECT_TRUE(has(final_c, "predicted"));
  EXPECT_FALSE(has(final_c, "repulsion"));
  EXPECT_TRUE(has(final_c, "obstacle at the end + trail"));
  EXPECT_FALSE(has(final_c, "obstacle + trail"));
}

// A crowd's frame, built by the recorder from a run: two listed agents
// crossing the arena, whose goals (17.5, 8.5) and (3.5, 12.5) are in the
// world file, so their pixels follow from the frame's layout alone.
TEST(FrameRendererTest, ACrowdFrameDrawsEachAgentsGoalAsACross) {
  const WorldDef world = LoadWorldFromString(R"(name: goals
arena: {width: 21, height: 21}
robot: {start: [10, 2], goal: [10, 18], radius: 0.3}
obstacles:
  behaviour: orca
  radius: 0.3
  crowd:
    agents: [{start: [3.5, 8.5], goal: [17.5, 8.5]}, {start: [17.5, 12.5], goal: [3.5, 12.5]}]
planners:
  A: {type: astar}
)",
                                             "goals.yaml");
  std::vector<FrameSnapshot> frames;
  FrameRecorder recorder(world, world.planners[0], 0, 1, [&](const FrameSnapshot& f) { frames.push_back(f); });
  SimulateRun(world, world.planners[0], 0, &recorder);
  ASSERT_GE(frames.size(), 2u);
  const FrameSnapshot& frame = frames[0];
  ASSERT_EQ(frame.obstacles.size(), 2u);
  FrameRenderer renderer(800);
  const Image image = renderer.Render(frame);
  for (const Vec2 goal : {Vec2(17.5, 8.5), Vec2(3.5, 12.5)}) {
    SCOPED_TRACE(goal.transpose());
    const Pixel centre = renderer.PixelAt(frame, goal);
    // One arena unit in pixels, and the cross's arm: 1.6 agent radii.
    const int unit = renderer.PixelAt(frame, goal + Vec2(1, 0)).x - centre.x;
    const int arm = static_cast<int>(0.3 * 1.6 * unit);
    ASSERT_GT(arm, 8);
    EXPECT_TRUE(Near(image.At(centre.x, centre.y), kObstacleColour, 0));
    for (int d : {-arm + 2, arm / 2, arm - 2}) {
      EXPECT_TRUE(Near(image.At(centre.x + d, centre.y), kObstacleColour, 0)) << "horizontal arm at " << d;
      EXPECT_TRUE(Near(image.At(centre.x, centre.y + d), kObstacleColour, 0)) << "vertical arm at " << d;
    }
    // A cross, not a disk: nothing red off its arms, nor past their ends.
    EXPECT_FALSE(Near(image.At(centre.x + arm / 2, centre.y + arm / 2), kObstacleColour, 40));
    EXPECT_FALSE(Near(image.At(centre.x, centre.y - arm - 3), kObstacleColour, 40));
  }
  const std::vector<std::string> legend = FrameLegend(frame);
  EXPECT_NE(std::find(legend.begin(), legend.end(), "agent goal"), legend.end());
  // Ballistic obstacles have no goal, and the paper's frames say nothing of one.
  const std::vector<std::string> paper = FrameLegend(KnownFrame());
  EXPECT_EQ(std::find(paper.begin(), paper.end(), "agent goal"), paper.end());
}

// What the legend says is what the strip shows: no shading swatch without a
// cells overlay.
TEST(FrameRendererTest, LegendStripHasAShadeSwatchOnlyForACellsOverlay) {
  FrameRenderer renderer(800);
  auto swatch_pixels = [&](const FrameSnapshot& frame) {
    const Image image = renderer.Render(frame);
    const int strip = renderer.PixelAt(frame, Vec2(0.0, frame.height)).y;  // the arena's top edge
    int count = 0;
    for (int y = 0; y < strip; ++y)
      for (int x = 0; x < image.width; ++x) count += image.At(x, y) == BlendOver(kRepulsionColour, kBackgroundColour);
    return count;
  };
  FrameSnapshot c = KnownFrame();
  c.planner_name = "C";
  c.overlays = {Overlay{"predicted", OverlayKind::kPaths}};
  EXPECT_EQ(swatch_pixels(c), 0);
  FrameSnapshot b = KnownFrame();
  b.overlays[0].cells.clear();
  EXPECT_GT(swatch_pixels(b), 20);
}

// Overlays are drawn without knowing the planner: each kind in its style,
// the n-th overlay of a kind in the n-th colour of its list.
TEST(FrameRendererTest, OverlaysOfEachKindAreDrawnInTheirColours) {
  FrameRenderer renderer(400);
  FrameSnapshot frame = KnownFrame();
  frame.outcome = "running";
  frame.overlays = {Overlay{"first", OverlayKind::kCells, {Cell{5, 20}}},
                    Overlay{"second", OverlayKind::kCells, {Cell{25, 30}}},
                    Overlay{"ring", OverlayKind::kDisks, {}, {}, {OverlayDisk{Vec2(30.0, 10.0), 1.5}}},
                    Overlay{"line", OverlayKind::kPaths, {}, {OverlayPath{{Vec2(8, 32), Vec2(28, 32)}, 0.0}}}};
  const Image image = renderer.Render(frame);
  auto at = [&](const Vec2& p) {
    const Pixel px = renderer.PixelAt(frame, p);
    return image.At(px.x, px.y);
  };
  const Rgba background = at(Vec2(36.2, 26.2));  // an empty spot inside a cell
  EXPECT_EQ(at(Vec2(5.5, 20.5)), BlendOver(kCellOverlayColours[0], background));
  EXPECT_EQ(at(Vec2(25.5, 30.5)), BlendOver(kCellOverlayColours[1], background));
  // The ring lies just outside the obstacle's disk of radius 1.5.
  const Pixel centre = renderer.PixelAt(frame, Vec2(30.0, 10.0));
  const Pixel rim = renderer.PixelAt(frame, Vec2(31.5, 10.0));
  int ring_pixels = 0;
  for (int x = centre.x; x <= rim.x + 4; ++x) ring_pixels += image.At(x, centre.y) == kDiskOverlayColours[0];
  EXPECT_GE(ring_pixels, 1);
  for (int x = centre.x; x < rim.x - 1; ++x) EXPECT_EQ(image.At(x, centre.y), kObstacleColour) << x;
  // In the arena, the dashed line has pixels of its colour along it, and
  // none elsewhere (the legend's swatch is above the arena).
  const int arena_top = renderer.PixelAt(frame, Vec2(0.0, frame.height)).y;
  int line_pixels = 0, elsewhere = 0;
  for (int y = arena_top; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (image.At(x, y) != kPathOverlayColours[0]) continue;
      (std::abs(y - renderer.PixelAt(frame, Vec2(8, 32)).y) <= 2 ? line_pixels : elsewhere)++;
    }
  EXPECT_GT(line_pixels, 20);
  EXPECT_EQ(elsewhere, 0);
  EXPECT_EQ(FrameLegend(frame).back(), "line");
}

// A legend longer than the image is wide (a lidar's frame, many overlays)
// goes on as many lines as it needs, and the arena moves down to make room;
// before, the entries past the right edge were cut off.
TEST(FrameRendererTest, ALegendTooLongForOneLineWrapsAndTheArenaMakesRoom) {
  FrameRenderer renderer(800);
  const FrameSnapshot one = KnownFrame();
  FrameSnapshot many = KnownFrame();
  for (int i = 0; i < 12; ++i) many.overlays.push_back(Overlay{"overlay number " + std::to_string(i), OverlayKind::kPaths});
  const int margin = 16;  // between the strip and the arena at 800 px (frame_layout.cc)
  const int top_one = renderer.PixelAt(one, Vec2(0.0, one.height)).y;
  const int top_many = renderer.PixelAt(many, Vec2(0.0, many.height)).y;
  EXPECT_GT(top_many, top_one + 20);  // at least one more line of legend text
  const Image image = renderer.Render(many);
  const Rgba background = image.At(1, 1);
  int ink = 0;  // in the rows the one-line strip did not have
  for (int y = top_one - margin; y < top_many - margin; ++y)
    for (int x = 0; x < image.width; ++x) ink += image.At(x, y) != background;
  EXPECT_GT(ink, 200);
}

TEST(FrameRendererTest, EveryPixelIsOpaque) {
  FrameRenderer renderer(256);
  const Image image = renderer.Render(examples::MovingObstaclesFrame(60, 10));
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) ASSERT_EQ(image.pixels[i], 255);
}

TEST(FrameRendererTest, EqualSnapshotsGiveIdenticalImages) {
  FrameRenderer renderer(400);
  const FrameSnapshot frame = examples::MovingObstaclesFrame(50, 10);
  const Image first = renderer.Render(frame);
  renderer.Render(examples::StaticMapFrame());
  const Image second = renderer.Render(frame);
  EXPECT_EQ(first.pixels, second.pixels);
  FrameRenderer other(400);
  EXPECT_EQ(other.Render(frame).pixels, first.pixels);
}

TEST(FrameRendererTest, RejectsAbsurdSizes) {
  EXPECT_THROW(FrameRenderer(0), RenderError);
  EXPECT_THROW(FrameRenderer(100000), RenderError);
}

// Writes the example figures of docs/RENDERING.md when DYNAV_RENDER_DOCS_DIR
// names a folder (see docs/RENDERING.md); skipped otherwise.
TEST(FrameRendererTest, WriteDocsImages) {
  const char* folder = std::getenv("DYNAV_RENDER_DOCS_DIR");
  if (folder == nullptr) GTEST_SKIP() << "DYNAV_RENDER_DOCS_DIR not set";
  FrameRenderer renderer(800);
  const std::string dir = folder;
  int tick = 30;  // the first moment B shades cells
  while (examples::MovingObstaclesFrame(tick, 10).overlays[0].cells.empty()) ++tick;
  WritePng(renderer.Render(examples::MovingObstaclesFrame(tick, 10)), dir + "/moving_obstacles.png");
  WritePng(renderer.Render(examples::StaticMapFrame()), dir + "/static_map_crash.png");
  GifWriter gif(dir + "/moving_obstacles.gif", 400, 400, 8);
  FrameRenderer small(400);
  for (int tick = 0; tick <= 97; tick += 2) gif.AddFrame(small.Render(examples::MovingObstaclesFrame(tick, 10)));
  gif.Finish();
}

}  // namespace
}  // namespace dynav
