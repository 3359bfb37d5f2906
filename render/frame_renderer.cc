// FrameRenderer: draws a FrameSnapshot with fixed-function OpenGL into an
// OSMesa buffer, reads it back, then writes the labels with FreeType.

#include "gl_library.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "dynav/render.h"
#include "frame_labels.h"
#include "frame_layout.h"
#include "osmesa_context.h"
#include "text_drawer.h"

namespace dynav {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A continuous robot's heading nose: its tip this many radii from the
// centre, its base on the rim this far either side of the heading.
constexpr double kNoseLength = 1.9;
constexpr double kNoseHalfAngle = 0.55;  // radians

void SetColour(Rgba c) { Gl().Color4ub(c.r, c.g, c.b, c.a); }

// Shape helpers emit vertices only: callers batch many shapes into one
// glBegin/glEnd, since each draw costs llvmpipe far more than its pixels.

// Axis-aligned rectangle in GL pixels, inside glBegin(GL_QUADS).
void RectVertices(double x0, double y0, double x1, double y1) {
  Gl().Vertex2d(x0, y0);
  Gl().Vertex2d(x1, y0);
  Gl().Vertex2d(x1, y1);
  Gl().Vertex2d(x0, y1);
}

// A rectangle's outline of the given thickness, drawn inside [x0, x1] x [y0, y1];
// inside Gl().Begin(GL_QUADS).
void OutlineVertices(double x0, double y0, double x1, double y1, double thick) {
  RectVertices(x0, y0, x1, y0 + thick);
  RectVertices(x0, y1 - thick, x1, y1);
  RectVertices(x0, y0 + thick, x0 + thick, y1 - thick);
  RectVertices(x1 - thick, y0 + thick, x1, y1 - thick);
}

// The annulus between radii inner and outer (inner 0: a disk) around (cx, cy),
// as segments quads; inside Gl().Begin(GL_QUADS).
void AnnulusVertices(double cx, double cy, double inner, double outer) {
  const int segments = std::clamp(static_cast<int>(outer * 2), 16, 64);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * kPi * i / segments;
    const double a1 = 2 * kPi * (i + 1) / segments;
    Gl().Vertex2d(cx + inner * std::cos(a0), cy + inner * std::sin(a0));
    Gl().Vertex2d(cx + outer * std::cos(a0), cy + outer * std::sin(a0));
    Gl().Vertex2d(cx + outer * std::cos(a1), cy + outer * std::sin(a1));
    Gl().Vertex2d(cx + inner * std::cos(a1), cy + inner * std::sin(a1));
  }
}

// A five-pointed star, point up, as quads centre-inner-outer-inner; inside
// Gl().Begin(GL_QUADS).
void StarVertices(double cx, double cy, double outer) {
  const double inner = outer * 0.45;
  auto corner = [&](int k) {
    const double radius = k % 2 == 0 ? outer : inner;
    const double angle = kPi / 2 + kPi * k / 5;
    Gl().Vertex2d(cx + radius * std::cos(angle), cy + radius * std::sin(angle));
  };
  for (int point = 0; point < 10; point += 2) {
    Gl().Vertex2d(cx, cy);
    corner(point - 1 + 10);
    corner(point);
    corner(point + 1);
  }
}

class FigurePainter {
 public:
  FigurePainter(const FrameSnapshot& frame, const FrameLayout& layout)
      : frame_(frame), layout_(layout) {}

  // Back to front: each element may cover the ones before it.
  void Paint() {
    Begin();
    PaintGrid();
    PaintStaticCells();
    PaintCellOverlays();
    PaintWalls();
    PaintScope();
    PaintFieldOfView();
    PaintPlannedPath();
    PaintTrails();
    PaintPathOverlays();
    PaintRobotPath();
    PaintStartAndGoal();
    PaintAgentGoals();
    PaintObstacles();
    PaintBeams();
    PaintEstimates();
    PaintDiskOverlays();
    PaintRobot();
  }

 private:
  double Px(double points) const { return points * layout_.unit_px; }

  // The GL rectangle of cell (x, y), inside Gl().Begin(GL_QUADS).
  void CellVertices(int x, int y) const {
    RectVertices(layout_.X(x), layout_.Y(y), layout_.X(x + 1), layout_.Y(y + 1));
  }

  void Begin() const {
    Gl().Viewport(0, 0, layout_.size, layout_.size);
    Gl().MatrixMode(GL_PROJECTION);
    Gl().LoadIdentity();
    Gl().Ortho(0, layout_.size, 0, layout_.size, -1, 1);
    Gl().MatrixMode(GL_MODELVIEW);
    Gl().LoadIdentity();
    Gl().Disable(GL_DEPTH_TEST);
    Gl().Disable(GL_LINE_SMOOTH);
    Gl().Disable(GL_LINE_STIPPLE);
    Gl().ShadeModel(GL_SMOOTH);
    Gl().Enable(GL_BLEND);
    // Colour: alpha-over; alpha: stays 1 over the opaque background.
    Gl().BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const Rgba bg = kBackgroundColour;
    Gl().ClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    Gl().Clear(GL_COLOR_BUFFER_BIT);
  }

  // One-pixel lines on the cell boundaries, left out when cells are too small
  // for them to read as a grid.
  void PaintGrid() const {
    if (layout_.cell_px < 3) return;
    SetColour(kGridColour);
    Gl().LineWidth(1);
    const double bottom = layout_.Y(0);
    const double top = layout_.Y(frame_.height);
    Gl().Begin(GL_LINES);  // one-pixel lines through pixel centres
    for (int i = 0; i <= frame_.width; ++i) {
      const double x = std::floor(layout_.X(i)) + 0.5;
      Gl().Vertex2d(x, bottom);
      Gl().Vertex2d(x, top);
    }
    for (int j = 0; j <= frame_.height; ++j) {
      const double y = std::floor(layout_.Y(j)) + 0.5;
      Gl().Vertex2d(layout_.X(0), y);
      Gl().Vertex2d(layout_.X(frame_.width), y);
    }
    Gl().End();
  }

  // One rectangle per horizontal run of static cells.
  void PaintStaticCells() const {
    const std::size_t cells = static_cast<std::size_t>(frame_.width) * frame_.height;
    if (frame_.static_cells.size() != cells) return;
    SetColour(kStaticCellColour);
    Gl().Begin(GL_QUADS);
    for (int y = 0; y < frame_.height; ++y) {
      const std::uint8_t* row = &frame_.static_cells[static_cast<std::size_t>(y) * frame_.width];
      for (int x = 0; x < frame_.width;) {
        if (row[x] == 0) {
          ++x;
          continue;
        }
        int end = x;
        while (end < frame_.width && row[end] != 0) ++end;
        RectVertices(layout_.X(x), layout_.Y(y), layout_.X(end), layout_.Y(y + 1));
        x = end;
      }
    }
    Gl().End();
  }

  // Each overlay of `kind` with its colour (OverlayColour).
  template <typename PaintOne>
  void ForEachOverlay(OverlayKind kind, PaintOne paint_one) const {
    for (const Overlay& overlay : frame_.overlays)
      if (overlay.kind == kind) paint_one(overlay, OverlayColour(frame_, overlay));
  }

  // Shaded cells, under everything but the grid and the static cells.
  void PaintCellOverlays() const {
    ForEachOverlay(OverlayKind::kCells, [&](const Overlay& overlay, Rgba colour) {
      SetColour(colour);
      Gl().Begin(GL_QUADS);
      for (const Cell& cell : overlay.cells) CellVertices(cell.x, cell.y);
      Gl().End();
    });
  }

  // The border walls, just outside the arena.
  void PaintWalls() const {
    const double t = layout_.wall_px;
    SetColour(kWallColour);
    Gl().Begin(GL_QUADS);
    OutlineVertices(layout_.X(0) - t, layout_.Y(0) - t, layout_.X(frame_.width) + t,
                    layout_.Y(frame_.height) + t, t);
    Gl().End();
  }

  // The square of Chebyshev radius scope_radius around the robot's cell,
  // clipped to the arena.
  void PaintScope() const {
    const Cell robot = CellAt(frame_.robot_position);
    const int r = std::max(0, frame_.scope_radius);
    const int x0 = std::max(0, robot.x - r);
    const int y0 = std::max(0, robot.y - r);
    const int x1 = std::min(frame_.width, robot.x + r + 1);
    const int y1 = std::min(frame_.height, robot.y + r + 1);
    if (x0 >= x1 || y0 >= y1) return;
    SetColour(kScopeColour);
    Gl().Begin(GL_QUADS);
    OutlineVertices(std::floor(layout_.X(x0)), std::floor(layout_.Y(y0)),
                    std::floor(layout_.X(x1)) + 1, std::floor(layout_.Y(y1)) + 1,
                    std::max(1.0, std::round(Px(2))));
    Gl().End();
  }

  void PaintPlannedPath() const {
    if (frame_.planned_path.size() < 2) return;
    Gl().Enable(GL_LINE_STIPPLE);
    Gl().LineStipple(std::max(1, static_cast<int>(std::lround(Px(3)))), 0x0F0F);
    Gl().LineWidth(static_cast<float>(std::max(1.0, Px(1.5))));
    SetColour(kPlannedPathColour);
    Gl().Begin(GL_LINE_STRIP);
    for (const Cell& cell : frame_.planned_path) {
      Gl().Vertex2d(layout_.X(cell.x + 0.5), layout_.Y(cell.y + 0.5));
    }
    Gl().End();
    Gl().Disable(GL_LINE_STIPPLE);
  }

  // Each obstacle's earlier centres, fading from clear (oldest) to
  // kTrailColour (newest), joined to its centre now.
  void PaintTrails() const {
    Gl().LineWidth(static_cast<float>(std::max(1.0, Px(1.5))));
    const Rgba c = kTrailColour;
    Gl().Begin(GL_LINES);
    for (const FrameObstacle& obstacle : frame_.obstacles) {
      const std::size_t n = obstacle.trail.size();
      auto point = [&](std::size_t i) {
        const Vec2& p = i < n ? obstacle.trail[i] : obstacle.position;
        Gl().Color4ub(c.r, c.g, c.b, static_cast<GLubyte>(c.a * (i + 1) / (n + 1)));
        Gl().Vertex2d(layout_.X(p.x()), layout_.Y(p.y()));
      };
      for (std::size_t i = 0; i < n; ++i) {
        point(i);
        point(i + 1);
      }
    }
    Gl().End();
  }

  // Dashed polylines (e.g. C's predicted obstacle centres over its
  // horizon), each with a thin ring of its end_radius at its end.
  void PaintPathOverlays() const {
    ForEachOverlay(OverlayKind::kPaths, [&](const Overlay& overlay, Rgba colour) {
      Gl().Enable(GL_LINE_STIPPLE);
      Gl().LineStipple(std::max(1, static_cast<int>(std::lround(Px(2)))), 0x3333);
      Gl().LineWidth(static_cast<float>(std::max(1.0, Px(1.5))));
      SetColour(colour);
      for (const OverlayPath& path : overlay.paths) {
        if (path.points.size() < 2) continue;
        Gl().Begin(GL_LINE_STRIP);
        for (const Vec2& p : path.points) Gl().Vertex2d(layout_.X(p.x()), layout_.Y(p.y()));
        Gl().End();
      }
      Gl().Disable(GL_LINE_STIPPLE);
      Gl().Begin(GL_QUADS);
      for (const OverlayPath& path : overlay.paths) {
        if (path.points.size() < 2 || path.end_radius <= 0.0) continue;
        const Vec2& end = path.points.back();
        const double radius = std::max(path.end_radius * layout_.cell_px, 1.0);
        AnnulusVertices(layout_.X(end.x()), layout_.Y(end.y()), radius - std::max(1.0, Px(1)), radius);
      }
      Gl().End();
    });
  }

  void PaintRobotPath() const {
    if (frame_.robot_path.empty()) return;
    Gl().LineWidth(static_cast<float>(std::max(1.5, Px(2.5))));
    SetColour(kRobotPathColour);
    Gl().Begin(GL_LINE_STRIP);
    for (const Vec2& p : frame_.robot_path) Gl().Vertex2d(layout_.X(p.x()), layout_.Y(p.y()));
    Gl().Vertex2d(layout_.X(frame_.robot_position.x()), layout_.Y(frame_.robot_position.y()));
    Gl().End();
  }

  void PaintStartAndGoal() const {
    const Vec2 start = CellCentre(frame_.start);
    const double half = std::max(layout_.cell_px * 0.8, Px(5));
    const Vec2 goal = CellCentre(frame_.goal);
    Gl().Begin(GL_QUADS);
    SetColour(kStartColour);
    RectVertices(layout_.X(start.x()) - half, layout_.Y(start.y()) - half,
                 layout_.X(start.x()) + half, layout_.Y(start.y()) + half);
    SetColour(kGoalColour);
    StarVertices(layout_.X(goal.x()), layout_.Y(goal.y()), std::max(layout_.cell_px * 1.6, Px(9)));
    Gl().End();
  }

  // A crowd agent's goal: a cross in the agent's colour, its arms longer
  // than the agent's disk so that they show round an agent standing on it,
  // and a faint line from the agent to it.
  void PaintAgentGoals() const {
    Gl().LineWidth(static_cast<float>(std::max(1.0, Px(1))));
    SetColour(kAgentGoalLineColour);
    Gl().Begin(GL_LINES);
    for (const FrameObstacle& agent : frame_.obstacles) {
      if (!agent.has_goal) continue;
      Gl().Vertex2d(layout_.X(agent.position.x()), layout_.Y(agent.position.y()));
      Gl().Vertex2d(layout_.X(agent.goal.x()), layout_.Y(agent.goal.y()));
    }
    Gl().End();
    SetColour(kObstacleColour);
    Gl().Begin(GL_QUADS);
    for (const FrameObstacle& agent : frame_.obstacles) {
      if (!agent.has_goal) continue;
      const double arm = std::max(agent.radius * layout_.cell_px * 1.6, Px(6));
      const double half = std::max(1.0, Px(1.25));
      const double x = layout_.X(agent.goal.x()), y = layout_.Y(agent.goal.y());
      RectVertices(x - arm, y - half, x + arm, y + half);
      RectVertices(x - half, y - arm, x + half, y + arm);
    }
    Gl().End();
  }

  // Red disks.
  void PaintObstacles() const {
    SetColour(kObstacleColour);
    Gl().Begin(GL_QUADS);
    for (const FrameObstacle& obstacle : frame_.obstacles) {
      const double radius = std::max(obstacle.radius * layout_.cell_px, 1.0);
      AnnulusVertices(layout_.X(obstacle.position.x()), layout_.Y(obstacle.position.y()), 0, radius);
    }
    Gl().End();
  }

  // The sensor's cone (a circle at 360 degrees), translucent, clipped to
  // the arena: the sensor sees nothing past the border.
  void PaintFieldOfView() const {
    const FrameSensor& sensor = frame_.sensor;
    if (!sensor.shown) return;
    Gl().Enable(GL_SCISSOR_TEST);
    Gl().Scissor(static_cast<GLint>(std::floor(layout_.X(0))), static_cast<GLint>(std::floor(layout_.Y(0))),
                 static_cast<GLsizei>(std::ceil(layout_.arena_width_px)),
                 static_cast<GLsizei>(std::ceil(layout_.arena_height_px)));
    const double r = sensor.range * layout_.cell_px;
    const double cx = layout_.X(sensor.centre.x()), cy = layout_.Y(sensor.centre.y());
    const int steps = std::max(8, static_cast<int>(std::ceil(sensor.half_angle * 32)));
    SetColour(kFieldOfViewColour);
    Gl().Begin(GL_TRIANGLES);
    for (int i = 0; i < steps; ++i) {
      const double a0 = sensor.heading - sensor.half_angle + 2.0 * sensor.half_angle * i / steps;
      const double a1 = sensor.heading - sensor.half_angle + 2.0 * sensor.half_angle * (i + 1) / steps;
      Gl().Vertex2d(cx, cy);
      Gl().Vertex2d(cx + r * std::cos(a0), cy + r * std::sin(a0));
      Gl().Vertex2d(cx + r * std::cos(a1), cy + r * std::sin(a1));
    }
    Gl().End();
    Gl().Disable(GL_SCISSOR_TEST);
  }

  // A lidar's beams, thin, from the robot to each return: grey to the map
  // or the range, orange to an obstacle.
  void PaintBeams() const {
    const FrameSensor& sensor = frame_.sensor;
    if (sensor.beam_ends.empty()) return;
    Gl().LineWidth(static_cast<float>(std::max(1.0, Px(0.6))));
    Gl().Begin(GL_LINES);
    for (size_t k = 0; k < sensor.beam_ends.size(); ++k) {
      SetColour(sensor.beam_foreground[k] ? kBeamHitColour : kBeamColour);
      Gl().Vertex2d(layout_.X(sensor.centre.x()), layout_.Y(sensor.centre.y()));
      Gl().Vertex2d(layout_.X(sensor.beam_ends[k].x()), layout_.Y(sensor.beam_ends[k].y()));
    }
    Gl().End();
  }

  // What the planner sensed, a thin ring on its estimated disk, so that it
  // shows beside the true (red) disk.
  void PaintEstimates() const {
    SetColour(kEstimateColour);
    Gl().Begin(GL_QUADS);
    for (const OverlayDisk& disk : frame_.sensor.estimates) {
      const double radius = std::max(disk.radius * layout_.cell_px, 1.0);
      const double half = std::max(1.0, Px(1.25));
      AnnulusVertices(layout_.X(disk.centre.x()), layout_.Y(disk.centre.y()), std::max(0.0, radius - half), radius + half);
    }
    Gl().End();
  }

  // A ring just outside each disk (e.g. B's obstacles on a collision course).
  void PaintDiskOverlays() const {
    ForEachOverlay(OverlayKind::kDisks, [&](const Overlay& overlay, Rgba colour) {
      SetColour(colour);
      Gl().Begin(GL_QUADS);
      for (const OverlayDisk& disk : overlay.disks) {
        const double radius = std::max(disk.radius * layout_.cell_px, 1.0);
        AnnulusVertices(layout_.X(disk.centre.x()), layout_.Y(disk.centre.y()), radius,
                        radius + std::max(1.5, Px(2.5)));
      }
      Gl().End();
    });
  }

  // The true disk, but never smaller than a few pixels so it stays visible;
  // a continuous robot's heading as a pointed nose beyond the rim and a
  // white line from the centre to it.
  void PaintRobot() const {
    const double cx = layout_.X(frame_.robot_position.x()), cy = layout_.Y(frame_.robot_position.y());
    const double radius = std::max(frame_.robot_radius * layout_.cell_px, Px(4));
    SetColour(kRobotColour);
    Gl().Begin(GL_QUADS);
    AnnulusVertices(cx, cy, 0, radius);
    if (frame_.robot_heading_shown) {
      // GL's y grows up, as the arena's does.
      const double h = frame_.robot_heading;
      const auto at = [&](double r, double angle) {
        Gl().Vertex2d(cx + r * std::cos(angle), cy + r * std::sin(angle));
      };
      at(0.0, h);
      at(radius, h - kNoseHalfAngle);
      at(kNoseLength * radius, h);
      at(radius, h + kNoseHalfAngle);
    }
    Gl().End();
    if (!frame_.robot_heading_shown) return;
    SetColour(kBackgroundColour);
    Gl().Begin(GL_QUADS);
    const double half = std::max(0.75, Px(0.75));
    const Vec2 along(std::cos(frame_.robot_heading), std::sin(frame_.robot_heading));
    const Vec2 side(-along.y() * half, along.x() * half);
    const Vec2 tip = 0.85 * radius * along;
    Gl().Vertex2d(cx + side.x(), cy + side.y());
    Gl().Vertex2d(cx - side.x(), cy - side.y());
    Gl().Vertex2d(cx + tip.x() - side.x(), cy + tip.y() - side.y());
    Gl().Vertex2d(cx + tip.x() + side.x(), cy + tip.y() + side.y());
    Gl().End();
  }

  const FrameSnapshot& frame_;
  const FrameLayout& layout_;
};

}  // namespace

class FrameRenderer::Impl {
 public:
  explicit Impl(int size)
      : size_(size),
        context_(size, size),
        title_(kLabelFontPath, LayOutFrame(size, 1, 1).title_font_px),
        legend_(kLabelFontPath, LayOutFrame(size, 1, 1).legend_font_px) {}

  // The frame's layout, its label strip as tall as its legend needs.
  FrameLayout LayoutOf(const FrameSnapshot& frame) {
    const FrameLayout one_line = LayOutFrame(size_, frame.width, frame.height);
    return LayOutFrame(size_, frame.width, frame.height, LegendLines(frame, one_line, &legend_));
  }

  void Render(const FrameSnapshot& frame, Image* image) {
    const FrameLayout layout = LayoutOf(frame);
    context_.MakeCurrent();
    FigurePainter(frame, layout).Paint();
    image->width = size_;
    image->height = size_;
    context_.ReadPixels(&image->pixels);
    DrawLabels(frame, layout, &title_, &legend_, image);
  }

  int size() const { return size_; }

 private:
  int size_;
  OsmesaContext context_;
  TextDrawer title_;
  TextDrawer legend_;
};

FrameRenderer::FrameRenderer(int size_px) {
  if (size_px < 64 || size_px > 8192) {
    throw RenderError("frame size must be 64 to 8192 pixels, not " + std::to_string(size_px));
  }
  impl_ = std::make_unique<Impl>(size_px);
}

FrameRenderer::~FrameRenderer() = default;
FrameRenderer::FrameRenderer(FrameRenderer&&) noexcept = default;
FrameRenderer& FrameRenderer::operator=(FrameRenderer&&) noexcept = default;

int FrameRenderer::size() const { return impl_->size(); }

Image FrameRenderer::Render(const FrameSnapshot& frame) {
  Image image;
  impl_->Render(frame, &image);
  return image;
}

void FrameRenderer::Render(const FrameSnapshot& frame, Image* image) { impl_->Render(frame, image); }

Pixel FrameRenderer::PixelAt(const FrameSnapshot& frame, const Vec2& p) const {
  const FrameLayout layout = impl_->LayoutOf(frame);
  return ImagePixel(layout, layout.X(p.x()), layout.Y(p.y()));
}

}  // namespace dynav
