// FrameRenderer: draws a FrameSnapshot with fixed-function OpenGL into an
// OSMesa buffer, reads it back, then writes the labels with FreeType.
#define GL_GLEXT_PROTOTYPES 1  // glBlendFuncSeparate (GL 1.4), exported by OSMesa
#include <GL/gl.h>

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

void SetColour(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }

// Axis-aligned rectangle in GL pixels.
void FillRectPx(double x0, double y0, double x1, double y1) {
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

// A rectangle's outline of the given thickness, drawn inside [x0, x1] x [y0, y1].
void OutlineRectPx(double x0, double y0, double x1, double y1, double thick) {
  FillRectPx(x0, y0, x1, y0 + thick);
  FillRectPx(x0, y1 - thick, x1, y1);
  FillRectPx(x0, y0 + thick, x0 + thick, y1 - thick);
  FillRectPx(x1 - thick, y0 + thick, x1, y1 - thick);
}

int DiskSegments(double radius_px) {
  return std::clamp(static_cast<int>(radius_px * 2), 16, 64);
}

void FillDiskPx(double cx, double cy, double radius) {
  const int segments = DiskSegments(radius);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(cx, cy);
  for (int i = 0; i <= segments; ++i) {
    const double angle = 2 * kPi * i / segments;
    glVertex2d(cx + radius * std::cos(angle), cy + radius * std::sin(angle));
  }
  glEnd();
}

void RingPx(double cx, double cy, double inner, double outer) {
  const int segments = DiskSegments(outer);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= segments; ++i) {
    const double c = std::cos(2 * kPi * i / segments);
    const double s = std::sin(2 * kPi * i / segments);
    glVertex2d(cx + inner * c, cy + inner * s);
    glVertex2d(cx + outer * c, cy + outer * s);
  }
  glEnd();
}

// A five-pointed star, point up; star-shaped around its centre, so one fan.
void FillStarPx(double cx, double cy, double outer) {
  const double inner = outer * 0.45;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(cx, cy);
  for (int i = 0; i <= 10; ++i) {
    const double radius = i % 2 == 0 ? outer : inner;
    const double angle = kPi / 2 + kPi * i / 5;
    glVertex2d(cx + radius * std::cos(angle), cy + radius * std::sin(angle));
  }
  glEnd();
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
    PaintRepulsion();
    PaintWalls();
    PaintScope();
    PaintPlannedPath();
    PaintTrails();
    PaintRobotPath();
    PaintStartAndGoal();
    PaintObstacles();
    PaintRobot();
  }

 private:
  double Px(double points) const { return points * layout_.unit_px; }

  // The GL rectangle of cell (x, y).
  void FillCell(int x, int y) const {
    FillRectPx(layout_.X(x), layout_.Y(y), layout_.X(x + 1), layout_.Y(y + 1));
  }

  void Begin() const {
    glViewport(0, 0, layout_.size, layout_.size);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, layout_.size, 0, layout_.size, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_LINE_STIPPLE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_BLEND);
    // Colour: alpha-over; alpha: stays 1 over the opaque background.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const Rgba bg = kBackgroundColour;
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  // One-pixel lines on the cell boundaries, left out when cells are too small
  // for them to read as a grid.
  void PaintGrid() const {
    if (layout_.cell_px < 3) return;
    SetColour(kGridColour);
    const double bottom = layout_.Y(0);
    const double top = layout_.Y(frame_.height);
    for (int i = 0; i <= frame_.width; ++i) {
      const double x = std::floor(layout_.X(i));
      FillRectPx(x, bottom, x + 1, top);
    }
    for (int j = 0; j <= frame_.height; ++j) {
      const double y = std::floor(layout_.Y(j));
      FillRectPx(layout_.X(0), y, layout_.X(frame_.width), y + 1);
    }
  }

  // One rectangle per horizontal run of static cells.
  void PaintStaticCells() const {
    const std::size_t cells = static_cast<std::size_t>(frame_.width) * frame_.height;
    if (frame_.static_cells.size() != cells) return;
    SetColour(kStaticCellColour);
    for (int y = 0; y < frame_.height; ++y) {
      const std::uint8_t* row = &frame_.static_cells[static_cast<std::size_t>(y) * frame_.width];
      for (int x = 0; x < frame_.width;) {
        if (row[x] == 0) {
          ++x;
          continue;
        }
        int end = x;
        while (end < frame_.width && row[end] != 0) ++end;
        FillRectPx(layout_.X(x), layout_.Y(y), layout_.X(end), layout_.Y(y + 1));
        x = end;
      }
    }
  }

  void PaintRepulsion() const {
    SetColour(kRepulsionColour);
    for (const Cell& cell : frame_.repulsion_cells) FillCell(cell.x, cell.y);
  }

  // The border walls, just outside the arena.
  void PaintWalls() const {
    const double t = layout_.wall_px;
    SetColour(kWallColour);
    OutlineRectPx(layout_.X(0) - t, layout_.Y(0) - t, layout_.X(frame_.width) + t,
                  layout_.Y(frame_.height) + t, t);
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
    OutlineRectPx(std::floor(layout_.X(x0)), std::floor(layout_.Y(y0)),
                  std::floor(layout_.X(x1)) + 1, std::floor(layout_.Y(y1)) + 1,
                  std::max(1.0, std::round(Px(2))));
  }

  void PaintPlannedPath() const {
    if (frame_.planned_path.size() < 2) return;
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(std::max(1, static_cast<int>(std::lround(Px(3)))), 0x0F0F);
    glLineWidth(static_cast<float>(std::max(1.0, Px(1.5))));
    SetColour(kPlannedPathColour);
    glBegin(GL_LINE_STRIP);
    for (const Cell& cell : frame_.planned_path) {
      glVertex2d(layout_.X(cell.x + 0.5), layout_.Y(cell.y + 0.5));
    }
    glEnd();
    glDisable(GL_LINE_STIPPLE);
  }

  // Each obstacle's earlier centres, fading from clear (oldest) to
  // kTrailColour (newest), joined to its centre now.
  void PaintTrails() const {
    glLineWidth(static_cast<float>(std::max(1.0, Px(1.5))));
    const Rgba c = kTrailColour;
    for (const FrameObstacle& obstacle : frame_.obstacles) {
      const std::size_t n = obstacle.trail.size();
      if (n == 0) continue;
      glBegin(GL_LINE_STRIP);
      for (std::size_t i = 0; i < n; ++i) {
        const auto alpha = static_cast<GLubyte>(c.a * (i + 1) / (n + 1));
        glColor4ub(c.r, c.g, c.b, alpha);
        glVertex2d(layout_.X(obstacle.trail[i].x()), layout_.Y(obstacle.trail[i].y()));
      }
      glColor4ub(c.r, c.g, c.b, c.a);
      glVertex2d(layout_.X(obstacle.position.x()), layout_.Y(obstacle.position.y()));
      glEnd();
    }
  }

  void PaintRobotPath() const {
    if (frame_.robot_path.empty()) return;
    glLineWidth(static_cast<float>(std::max(1.5, Px(2.5))));
    SetColour(kRobotPathColour);
    glBegin(GL_LINE_STRIP);
    for (const Vec2& p : frame_.robot_path) glVertex2d(layout_.X(p.x()), layout_.Y(p.y()));
    glVertex2d(layout_.X(frame_.robot_position.x()), layout_.Y(frame_.robot_position.y()));
    glEnd();
  }

  void PaintStartAndGoal() const {
    const Vec2 start = CellCentre(frame_.start);
    const double half = std::max(layout_.cell_px * 0.8, Px(5));
    SetColour(kStartColour);
    FillRectPx(layout_.X(start.x()) - half, layout_.Y(start.y()) - half,
               layout_.X(start.x()) + half, layout_.Y(start.y()) + half);
    const Vec2 goal = CellCentre(frame_.goal);
    SetColour(kGoalColour);
    FillStarPx(layout_.X(goal.x()), layout_.Y(goal.y()), std::max(layout_.cell_px * 1.6, Px(9)));
  }

  // Red disks; those on a collision course (B's test) get a dark ring.
  void PaintObstacles() const {
    for (const FrameObstacle& obstacle : frame_.obstacles) {
      const double cx = layout_.X(obstacle.position.x());
      const double cy = layout_.Y(obstacle.position.y());
      const double radius = std::max(obstacle.radius * layout_.cell_px, 1.0);
      SetColour(kObstacleColour);
      FillDiskPx(cx, cy, radius);
      if (obstacle.on_collision_course) {
        SetColour(kObstacleAlertColour);
        RingPx(cx, cy, radius, radius + std::max(1.5, Px(2.5)));
      }
    }
  }

  // The true disk, but never smaller than a few pixels so it stays visible.
  void PaintRobot() const {
    SetColour(kRobotColour);
    FillDiskPx(layout_.X(frame_.robot_position.x()), layout_.Y(frame_.robot_position.y()),
               std::max(frame_.robot_radius * layout_.cell_px, Px(4)));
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

  Image Render(const FrameSnapshot& frame) {
    const FrameLayout layout = LayOutFrame(size_, frame.width, frame.height);
    context_.MakeCurrent();
    FigurePainter(frame, layout).Paint();
    Image image;
    image.width = size_;
    image.height = size_;
    context_.ReadPixels(&image.pixels);
    DrawLabels(frame, layout, &title_, &legend_, &image);
    return image;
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

Image FrameRenderer::Render(const FrameSnapshot& frame) { return impl_->Render(frame); }

Pixel FrameRenderer::PixelAt(const FrameSnapshot& frame, const Vec2& p) const {
  const FrameLayout layout = LayOutFrame(impl_->size(), frame.width, frame.height);
  return ImagePixel(layout, layout.X(p.x()), layout.Y(p.y()));
}

}  // namespace dynav
