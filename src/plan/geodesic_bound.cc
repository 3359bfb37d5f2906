#include "plan/geodesic_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynav {
namespace {

// A segment must cross a blocked square shrunk by this to count as blocked:
// rounding may then call a grazing segment visible, never a clear one
// blocked, so the distances only err low.
constexpr double kVisibilitySlack = 1e-9;
// Above this many corners the visibility graph (corners squared tests) is
// not built and the bound is 0.
constexpr int kMaxCorners = 600;

// Whether segment a-b meets the closed box [lo, hi] (Liang-Barsky).
bool SegmentMeetsBox(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u0 = (lo[k] - a[k]) / d[k], u1 = (hi[k] - a[k]) / d[k];
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

GeodesicBound::GeodesicBound(const ArenaDef& arena, const Vec2& goal, double goal_radius)
    : width_(arena.width), height_(arena.height), blocked_(arena.blocked), goal_(goal), goal_radius_(goal_radius) {}

void GeodesicBound::Build() {
  built_ = true;
  if (blocked_.empty()) return;
  const Vec2& goal = goal_;
  // Cells that meet the goal disk are dropped: the disk is then clear, so a
  // path ending in it extends to the goal's centre within goal_radius.
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const Vec2 nearest(std::clamp(goal.x(), double(x), x + 1.0), std::clamp(goal.y(), double(y), y + 1.0));
      if ((nearest - goal).norm() <= goal_radius_) blocked_[static_cast<size_t>(y) * width_ + x] = 0;
    }
  // Shortest paths among the squares bend only at their convex corners and
  // where two squares meet at a corner (a grid point with one blocked cell
  // of four, or two diagonal ones). Segments between points of the arena
  // stay in it (it is convex), so the border needs no test of its own.
  for (int j = 0; j <= height_; ++j)
    for (int i = 0; i <= width_; ++i) {
      const bool sw = IsBlocked(i - 1, j - 1), se = IsBlocked(i, j - 1), nw = IsBlocked(i - 1, j), ne = IsBlocked(i, j);
      const int count = sw + se + nw + ne;
      if (count == 1 || (count == 2 && sw == ne)) corners_.push_back(Vec2(i, j));
    }
  if (corners_.empty() || static_cast<int>(corners_.size()) > kMaxCorners) return;
  active_ = true;
  // Dijkstra from the goal over the visibility graph (dense: corners are few).
  const double inf = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(corners_.size());
  corner_dist_.assign(n, inf);
  for (int v = 0; v < n; ++v)
    if (Visible(corners_[v], goal_)) corner_dist_[v] = (corners_[v] - goal_).norm();
  std::vector<bool> done(n, false);
  for (int round = 0; round < n; ++round) {
    int u = -1;
    for (int v = 0; v < n; ++v)
      if (!done[v] && (u < 0 || corner_dist_[v] < corner_dist_[u])) u = v;
    if (u < 0 || corner_dist_[u] == inf) break;
    done[u] = true;
    for (int v = 0; v < n; ++v) {
      const double via = corner_dist_[u] + (corners_[u] - corners_[v]).norm();
      if (!done[v] && via < corner_dist_[v] && Visible(corners_[u], corners_[v])) corner_dist_[v] = via;
    }
  }
  cell_dist_.assign(static_cast<size_t>(width_) * height_, -1.0f);
}

// Outside the arena counts as blocked: the centre stays inside it, so a wall
// that meets the border cannot be passed along the border.
bool GeodesicBound::IsBlocked(int x, int y) const {
  return x < 0 || y < 0 || x >= width_ || y >= height_ || blocked_[static_cast<size_t>(y) * width_ + x] != 0;
}

bool GeodesicBound::Visible(const Vec2& a, const Vec2& b) const {
  // The columns the segment passes, and in each the rows its part there spans.
  const int x_lo = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()))));
  const int x_hi = std::min(width_ - 1, static_cast<int>(std::floor(std::max(a.x(), b.x()))));
  for (int x = x_lo; x <= x_hi; ++x) {
    double y0 = a.y(), y1 = b.y();
    if (a.x() != b.x()) {
      const double t0 = std::clamp((x - a.x()) / (b.x() - a.x()), 0.0, 1.0);
      const double t1 = std::clamp((x + 1 - a.x()) / (b.x() - a.x()), 0.0, 1.0);
      y0 = a.y() + t0 * (b.y() - a.y());
      y1 = a.y() + t1 * (b.y() - a.y());
    }
    const int y_lo = std::max(0, static_cast<int>(std::floor(std::min(y0, y1))) - 1);
    const int y_hi = std::min(height_ - 1, static_cast<int>(std::floor(std::max(y0, y1))) + 1);
    for (int y = y_lo; y <= y_hi; ++y)
      if (IsBlocked(x, y) && SegmentMeetsBox(a, b, Vec2(x + kVisibilitySlack, y + kVisibilitySlack),
                                             Vec2(x + 1 - kVisibilitySlack, y + 1 - kVisibilitySlack)))
        return false;
  }
  return true;
}

double GeodesicBound::CentreDistance(int cell) {
  float& slot = cell_dist_[cell];
  if (slot >= 0.0f) return slot;
  const Vec2 c = CellCentre(Cell{cell % width_, cell / width_});
  double best = std::numeric_limits<double>::infinity();
  if (Visible(c, goal_)) {
    best = (c - goal_).norm();
  } else {
    for (size_t v = 0; v < corners_.size(); ++v) {
      const double via = (c - corners_[v]).norm() + corner_dist_[v];
      if (via < best && Visible(c, corners_[v])) best = via;
    }
  }
  // Stored rounded down, so the float never exceeds the distance.
  slot = std::nextafter(static_cast<float>(best), 0.0f);
  return slot;
}

double GeodesicBound::LowerBound(const Vec2& position) {
  if (!built_) Build();
  const Cell c = CellAt(position);
  if (!active_ || IsBlocked(c.x, c.y)) return 0.0;
  // Within its (free, convex) cell the centre is at most sqrt(2) / 2 from
  // the cell's centre in a straight line, and from the end of a path in the
  // goal region a straight line of at most goal_radius leads to the goal
  // (the goal disk is clear): so a path from position to the region is at
  // least the centre's shortest path to the goal less both.
  return std::max(0.0, CentreDistance(c.y * width_ + c.x) - 0.7071067811865476 - goal_radius_);
}

}  // namespace dynav
