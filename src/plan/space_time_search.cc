#include "plan/space_time_search.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>

#include "collision/swept_box.h"
#include "dynav/model.h"
#include "collision/swept_circle.h"

namespace dynav {
namespace {

// Cells whose centre lies within this of a capsule's edge get the exact
// test: far above the rounding of SweepCircles on arena-sized numbers
// (about 1e-13), far below any distance that matters.
constexpr double kEdgeBand = 1e-7;
// A relative path bent by more than this is rasterised substep by substep.
constexpr double kMaxBend = 1e-3;

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(lo < hi); }
  void Join(double a, double b) {
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
};

// A segment a-b with what every row's chord of its capsules needs.
struct Segment {
  Segment(const Vec2& from, const Vec2& to) : a(from), b(to), u(to - from), l2(u.squaredNorm()), len(std::sqrt(l2)) {}
  Vec2 a, b, u;
  double l2, len;
};

// The x for which (x, py) is closer than r to the segment, for r = outer and
// r = inner: the row's chords of the two capsules, convex sets, so each is
// the union of the chords of its two end disks and of its band, one
// interval. The band's extent along the segment is the same for both radii.
void CapsuleChords(const Segment& s, double outer, double inner, double py, Interval* out, Interval* in) {
  const double dya = py - s.a.y(), dyb = py - s.b.y();
  for (const auto& [x, dy] : {std::pair<double, double>{s.a.x(), dya}, {s.b.x(), dyb}}) {
    const double d2 = dy * dy;
    if (d2 < outer * outer) {
      const double h = std::sqrt(outer * outer - d2);
      out->Join(x - h, x + h);
      if (d2 < inner * inner) {
        const double hi = std::sqrt(inner * inner - d2);
        in->Join(x - hi, x + hi);
      }
    }
  }
  if (s.l2 <= 0.0) return;
  const Vec2& u = s.u;
  const double inf = std::numeric_limits<double>::infinity();
  // 0 <= u . (x - a.x, dy) <= l2: the point projects inside the segment.
  double p_lo = -inf, p_hi = inf;
  if (u.x() != 0.0) {
    p_lo = s.a.x() + (0.0 - u.y() * dya) / u.x();
    p_hi = s.a.x() + (s.l2 - u.y() * dya) / u.x();
    if (p_lo > p_hi) std::swap(p_lo, p_hi);
  } else if (u.y() * dya < 0.0 || u.y() * dya > s.l2) {
    return;
  }
  // |u x (x - a.x, dy)| < r |u|: the point is within r of the line.
  for (const auto& [r, chord] : {std::pair<double, Interval*>{outer, out}, {inner, in}}) {
    if (r <= 0.0) continue;
    const double rl = r * s.len;
    double c_lo = -inf, c_hi = inf;
    if (u.y() != 0.0) {
      c_lo = s.a.x() + (u.x() * dya - rl) / u.y();
      c_hi = s.a.x() + (u.x() * dya + rl) / u.y();
      if (c_lo > c_hi) std::swap(c_lo, c_hi);
    } else if (std::abs(u.x() * dya) >= rl) {
      continue;
    }
    const double lo = std::max(p_lo, c_lo), hi = std::min(p_hi, c_hi);
    if (lo < hi) chord->Join(lo, hi);
  }
}

// How far the polyline q[0..n] strays from the segment q[0]-q[n]: the
// largest distance of a vertex from it, or infinity when the vertices do
// not progress monotonically along it (then the segment may not lie within
// that distance of the polyline). Within the bend, the union of the
// polyline's capsules lies between the segment's capsules of radius
// contact - bend and contact + bend.
double PolylineBend(const Vec2* q, int n) {
  const Vec2 u = q[n] - q[0];
  const double l2 = u.squaredNorm();
  double bend = 0.0, last = 0.0;
  for (int k = 1; k < n; ++k) {
    const Vec2 w = q[k] - q[0];
    if (l2 <= 0.0) {
      bend = std::max(bend, w.norm());
      continue;
    }
    const double t = w.dot(u) / l2;
    if (t < last || t > 1.0) return std::numeric_limits<double>::infinity();
    last = t;
    bend = std::max(bend, (w - t * u).norm());
  }
  return bend;
}

// First and last cell x whose centre x + 0.5 lies strictly inside (lo, hi).
void CentresInside(double lo, double hi, int* first, int* last) {
  *first = static_cast<int>(std::floor(lo - 0.5)) + 1;
  *last = static_cast<int>(std::ceil(hi - 0.5)) - 1;
}

void ShiftRowOr(const std::uint64_t* src, std::uint64_t* dst, int words, int dx) {
  if (dx == 0) {
    for (int w = 0; w < words; ++w) dst[w] |= src[w];
  } else if (dx > 0) {
    for (int w = 0; w < words; ++w) dst[w] |= (src[w] << dx) | (w > 0 ? src[w - 1] >> (64 - dx) : 0);
  } else {
    const int k = -dx;
    for (int w = 0; w < words; ++w) dst[w] |= (src[w] >> k) | (w + 1 < words ? src[w + 1] << (64 - k) : 0);
  }
}

}  // namespace

std::unique_ptr<SpaceTimeSearch> SpaceTimeSearch::ForRun(const RunContext& context) {
  if (context.model != nullptr && context.model->space_time() != nullptr)
    return std::make_unique<SpaceTimeSearch>(*context.model->space_time());
  return std::make_unique<SpaceTimeSearch>(*context.world);
}

SpaceTimeSearch::SpaceTimeSearch(const WorldDef& world)
    : width_(world.arena.width),
      height_(world.arena.height),
      words_per_row_((world.arena.width + 63) / 64),
      robot_radius_(world.robot.radius),
      max_speed_(world.robot.max_speed),
      arena_(world.arena) {
  assert(max_speed_ < 64);
  for (int vx = -max_speed_; vx <= max_speed_; ++vx)
    for (int vy = -max_speed_; vy <= max_speed_; ++vy) moves_.push_back(MoveCommand{vx, vy});
  std::stable_sort(moves_.begin(), moves_.end(), [](MoveCommand a, MoveCommand b) {
    return a.vx * a.vx + a.vy * a.vy < b.vx * b.vx + b.vy * b.vy;
  });
  const size_t size = static_cast<size_t>(height_) * words_per_row_;
  const auto is_static = [this](int x, int y) { return arena_.IsBlocked(Cell{x, y}); };
  const double r = robot_radius_;
  static_free_.assign(moves_.size(), Bits(size, 0));
  for (size_t m = 0; m < moves_.size(); ++m) {
    const Vec2 v(moves_[m].vx, moves_[m].vy);
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const Cell to{x + moves_[m].vx, y + moves_[m].vy};
        if (!arena_.Contains(to)) continue;
        const Vec2 p = CellCentre(Cell{x, y});
        const Vec2 lo = p.cwiseMin(p + v), hi = p.cwiseMax(p + v);
        // Clear of the border by more than r with no static cells: no test needed.
        const bool clear = arena_.blocked.empty() && lo.x() - r > 0.0 && lo.y() - r > 0.0 &&
                           hi.x() + r < width_ && hi.y() + r < height_;
        if (clear || !SweepDiskStatic(p, p + v, r, width_, height_, is_static).hit) Set(&static_free_[m], Cell{x, y});
      }
    }
  }
  goal_.assign(size, 0);
  const double tolerance = world.robot.EffectiveGoalTolerance();
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const Cell c{x, y};
      if (c == world.robot.goal || (CellCentre(c) - CellCentre(world.robot.goal)).norm() < tolerance)
        Set(&goal_, c);
    }
  blocked_.assign(moves_.size(), Bits(size, 0));
}

bool SpaceTimeSearch::Test(const Bits& bits, Cell c) const {
  const size_t word = static_cast<size_t>(c.y) * words_per_row_ + c.x / 64;
  return (bits[word] >> (c.x % 64)) & 1u;
}

void SpaceTimeSearch::Set(Bits* bits, Cell c) const {
  (*bits)[static_cast<size_t>(c.y) * words_per_row_ + c.x / 64] |= std::uint64_t{1} << (c.x % 64);
}

void SpaceTimeSearch::SetRange(Bits* bits, int y, int x0, int x1) const {
  std::uint64_t* row = bits->data() + static_cast<size_t>(y) * words_per_row_;
  for (int x = x0; x <= x1;) {
    const int bit = x % 64, n = std::min(64 - bit, x1 - x + 1);
    row[x / 64] |= (n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1)) << bit;
    x += n;
  }
}

bool SpaceTimeSearch::IsGoal(Cell c) const { return arena_.Contains(c) && Test(goal_, c); }

bool SpaceTimeSearch::StaticMoveIsFree(Cell from, int move) const {
  return arena_.Contains(from) && Test(static_free_[move], from);
}

bool SpaceTimeSearch::ExactObstacleHit(const ObstacleFuture& future, Cell from, int move, int tick,
                                       double margin) const {
  // The simulator's own arguments (src/sim/simulation.cc, Advance).
  const Vec2 p = CellCentre(from);
  const Vec2 v(moves_[move].vx, moves_[move].vy);
  const int s_count = future.substeps;
  for (int s = 0; s < s_count; ++s) {
    const Vec2 robot_from = p + v * (double(s) / s_count);
    const Vec2 robot_to = p + v * (double(s + 1) / s_count);
    const int b = tick * s_count + s;
    for (int i = 0; i < future.count(); ++i) {
      const double contact = future.radii[i] + robot_radius_ + margin;
      if (SweepCircles(robot_from, robot_to, future.At(b, i), future.At(b + 1, i), contact).hit) return true;
    }
  }
  return false;
}

bool SpaceTimeSearch::MoveIsFree(const ObstacleFuture& future, Cell from, int move, int tick,
                                 double margin) const {
  return StaticMoveIsFree(from, move) && !ExactObstacleHit(future, from, move, tick, margin);
}

void SpaceTimeSearch::RasterCapsule(const Vec2& q0, const Vec2& q1, double contact, double band, int m,
                                    const Box& box) {
  const double outer = contact + band, inner = contact - band;
  const int y0 = std::max(box.y0, static_cast<int>(std::floor(std::min(q0.y(), q1.y()) - outer - 0.5)));
  const int y1 = std::min(box.y1, static_cast<int>(std::ceil(std::max(q0.y(), q1.y()) + outer - 0.5)));
  const Segment segment(q0, q1);
  for (int y = y0; y <= y1; ++y) {
    Interval out, in;
    CapsuleChords(segment, outer, inner, y + 0.5, &out, &in);
    if (out.empty()) continue;
    int ox0, ox1;
    CentresInside(out.lo, out.hi, &ox0, &ox1);
    ox0 = std::max(ox0, box.x0);
    ox1 = std::min(ox1, box.x1);
    if (ox0 > ox1) continue;
    // Centres inside the inner chord are hit for certain; the cells between
    // the chords are settled by the exact test (MarkObstacleMoves).
    int ix0 = ox1 + 1, ix1 = ox1;
    if (!in.empty()) {
      CentresInside(in.lo, in.hi, &ix0, &ix1);
      ix0 = std::max(ix0, ox0);
      ix1 = std::min(ix1, ox1);
    }
    if (ix0 > ix1) {
      for (int x = ox0; x <= ox1; ++x) uncertain_.push_back({Cell{x, y}, m});
      continue;
    }
    SetRange(&blocked_[m], y, ix0, ix1);
    for (int x = ox0; x < ix0; ++x) uncertain_.push_back({Cell{x, y}, m});
    for (int x = ix1 + 1; x <= ox1; ++x) uncertain_.push_back({Cell{x, y}, m});
  }
}

void SpaceTimeSearch::MarkObstacleMoves(const ObstacleFuture& future, int tick, double margin, const Box& box,
                                        const Bits& reach) {
  const int s_count = future.substeps;
  for (Bits& bits : blocked_)
    std::fill(bits.begin() + static_cast<size_t>(box.y0) * words_per_row_,
              bits.begin() + static_cast<size_t>(box.y1 + 1) * words_per_row_, 0);
  uncertain_.clear();
  relative_.resize(static_cast<size_t>(s_count) + 1);
  for (int i = 0; i < future.count(); ++i) {
    const double contact = future.radii[i] + robot_radius_ + margin;
    // Cull: start cells that can meet this obstacle lie within contact plus
    // the robot's move of its path over the tick.
    Vec2 lo = future.At(tick * s_count, i), hi = lo;
    for (int k = 1; k <= s_count; ++k) {
      lo = lo.cwiseMin(future.At(tick * s_count + k, i));
      hi = hi.cwiseMax(future.At(tick * s_count + k, i));
    }
    const double reach_out = contact + 2.0 * max_speed_ + 1.0;
    if (hi.x() + reach_out < box.x0 || lo.x() - reach_out > box.x1 + 1 || hi.y() + reach_out < box.y0 ||
        lo.y() - reach_out > box.y1 + 1)
      continue;
    for (size_t m = 0; m < moves_.size(); ++m) {
      // Start cells p that collide: |p - q(t)| < contact for some t, with
      // q(t) the obstacle minus the robot's own displacement, a polyline
      // through q_k (k = 0..substeps).
      const Vec2 v(moves_[m].vx, moves_[m].vy);
      for (int k = 0; k <= s_count; ++k) relative_[k] = future.At(tick * s_count + k, i) - v * (double(k) / s_count);
      const double bend = PolylineBend(relative_.data(), s_count);
      if (bend <= kMaxBend) {
        // Straight to within bend (an obstacle moving uniformly over the
        // tick): one capsule, its edge band widened by the bend.
        RasterCapsule(relative_[0], relative_[s_count], contact, kEdgeBand + bend, static_cast<int>(m), box);
      } else {
        for (int k = 0; k < s_count; ++k)
          RasterCapsule(relative_[k], relative_[k + 1], contact, kEdgeBand, static_cast<int>(m), box);
      }
    }
  }
  for (const auto& [cell, m] : uncertain_) {
    if (!Test(reach, cell) || Test(blocked_[m], cell)) continue;
    if (ExactObstacleHit(future, cell, m, tick, margin)) Set(&blocked_[m], cell);
  }
}

SpaceTimePath SpaceTimeSearch::Search(const ObstacleFuture& future, const SpaceTimeQuery& query,
                                      const FutureExtender& extend) {
  SpaceTimePath path;
  const size_t size = static_cast<size_t>(height_) * words_per_row_;
  std::vector<Bits> layers(1, Bits(size, 0));
  Set(&layers[0], query.start);
  Box box{query.start.x, query.start.y, query.start.x, query.start.y};
  Cell end = query.start;
  bool reached = IsGoal(query.start);
  path.cells_swept = 1;
  for (int t = 0; t < query.horizon && !reached; ++t) {
    const int tick = query.start_tick + t;
    if (extend) extend(tick + 1);
    if (future.ticks() < tick + 1) break;
    MarkObstacleMoves(future, tick, query.margin, box, layers[t]);
    Bits next(size, 0);
    const Bits& now = layers[t];
    std::vector<std::uint64_t> row(words_per_row_);
    for (size_t m = 0; m < moves_.size(); ++m) {
      const MoveCommand v = moves_[m];
      for (int y = box.y0; y <= box.y1; ++y) {
        const int ty = y + v.vy;
        if (ty < 0 || ty >= height_) continue;
        const size_t at = static_cast<size_t>(y) * words_per_row_;
        bool any = false;
        for (int w = 0; w < words_per_row_; ++w) {
          row[w] = now[at + w] & static_free_[m][at + w] & ~blocked_[m][at + w];
          any |= row[w] != 0;
        }
        if (any) ShiftRowOr(row.data(), next.data() + static_cast<size_t>(ty) * words_per_row_, words_per_row_, v.vx);
      }
    }
    int count = 0;
    for (std::uint64_t w : next) count += __builtin_popcountll(w);
    if (count == 0) break;
    path.cells_swept += count;
    box = Box{std::max(0, box.x0 - max_speed_), std::max(0, box.y0 - max_speed_),
              std::min(width_ - 1, box.x1 + max_speed_), std::min(height_ - 1, box.y1 + max_speed_)};
    layers.push_back(std::move(next));
    for (size_t w = 0; w < size && !reached; ++w) {
      const std::uint64_t hit = layers.back()[w] & goal_[w];
      if (hit != 0) {
        reached = true;
        end = Cell{static_cast<int>(w % words_per_row_) * 64 + __builtin_ctzll(hit),
                   static_cast<int>(w / words_per_row_)};
      }
    }
  }
  const int depth = static_cast<int>(layers.size()) - 1;
  if (!reached && depth > 0) {
    // The deepest layer's cell of least terminal cost.
    float best = std::numeric_limits<float>::infinity();
    bool found = false;
    const Bits& last = layers.back();
    for (size_t w = 0; w < size; ++w) {
      for (std::uint64_t bits = last[w]; bits != 0; bits &= bits - 1) {
        const Cell c{static_cast<int>(w % words_per_row_) * 64 + __builtin_ctzll(bits),
                     static_cast<int>(w / words_per_row_)};
        const float cost = query.terminal_cost ? (*query.terminal_cost)[c.y * width_ + c.x] : 0.0f;
        if (!found || cost < best) best = cost, end = c, found = true;
        if (!query.terminal_cost) break;
      }
      if (found && !query.terminal_cost) break;
    }
  }
  path.reached = reached;
  path.ticks = depth;
  // Back from the end: at each layer a predecessor whose move the exact test
  // passes (one exists, since the sweep put the cell there); the shortest
  // move first, so waits fall late and the robot makes progress early.
  path.cells.assign(depth + 1, end);
  path.moves.assign(depth, MoveCommand{});
  for (int t = depth - 1; t >= 0; --t) {
    const Cell to = path.cells[t + 1];
    bool found = false;
    for (int m = 0; m < move_count() && !found; ++m) {
      const Cell from{to.x - moves_[m].vx, to.y - moves_[m].vy};
      if (!arena_.Contains(from) || !Test(layers[t], from)) continue;
      if (!MoveIsFree(future, from, m, query.start_tick + t, query.margin)) continue;
      path.cells[t] = from;
      path.moves[t] = moves_[m];
      found = true;
    }
    assert(found);
  }
  return path;
}

const std::vector<float>& SpaceTimeSearch::CostToGo() const {
  if (!cost_to_go_.empty()) return cost_to_go_;
  const float inf = std::numeric_limits<float>::infinity();
  cost_to_go_.assign(static_cast<size_t>(width_) * height_, inf);
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (Test(goal_, Cell{x, y})) cost_to_go_[y * width_ + x] = 0.0f, open.push({0.0f, y * width_ + x});
  std::vector<float> length(moves_.size());
  for (size_t m = 0; m < moves_.size(); ++m)
    length[m] = static_cast<float>(std::hypot(moves_[m].vx, moves_[m].vy));
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (d > cost_to_go_[index]) continue;
    const Cell to{index % width_, index / width_};
    for (size_t m = 1; m < moves_.size(); ++m) {
      const Cell from{to.x - moves_[m].vx, to.y - moves_[m].vy};
      if (!StaticMoveIsFree(from, static_cast<int>(m))) continue;
      const float nd = d + length[m];
      float& slot = cost_to_go_[from.y * width_ + from.x];
      if (nd < slot) slot = nd, open.push({nd, from.y * width_ + from.x});
    }
  }
  return cost_to_go_;
}

}  // namespace dynav
