// ORCA from van den Berg, Guy, Lin and Manocha (2011): half-planes of
// permitted velocities, the 2-D linear program over them and its 3-D
// fallback, neighbours by a k-d tree (nanoflann). See orca.h.
#include "plan/orca.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace dynav {
namespace {

// Below this a half-plane counts as satisfied, and 1-D intervals as
// non-empty: rounding, not geometry.
constexpr double kOrcaEps = 1e-9;

double OrcaCross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The solvers read half-planes in place: normal . x >= offset, where the
// 3-D program's planes projected onto another's line have normals that are
// differences of unit normals, not unit themselves.
struct OrcaPlanes {
  const OrcaHalfPlane* data;
  size_t size;
  const OrcaHalfPlane& operator[](size_t i) const { return data[i]; }
};

// What a program optimises: the point nearest target, or the farthest along
// the unit direction target.
enum class OrcaObjective { kNearest, kDirection };

// The optimum on the line of constraints[i] subject to the disk and
// constraints[0, i): the 1-D step of the incremental algorithm. current
// breaks ties of a direction objective perpendicular to the line.
bool OptimumOnLine(OrcaPlanes constraints, size_t i, double max_speed, OrcaObjective objective, const Vec2& target,
                   const Vec2& current, Vec2* out) {
  const Vec2 n = constraints[i].normal;
  const double n2 = n.squaredNorm();
  if (n2 == 0.0) {  // 0 >= offset: all or nothing
    *out = current;
    return constraints[i].offset <= kOrcaEps;
  }
  const Vec2 x0 = n * (constraints[i].offset / n2);         // the line's point nearest 0
  const Vec2 d = Vec2(-n.y(), n.x()) / std::sqrt(n2);  // along the line
  const double room = max_speed * max_speed - x0.squaredNorm();
  if (room < -kOrcaEps) return false;  // the line misses the disk
  double hi = std::sqrt(std::max(room, 0.0)), lo = -hi;
  for (size_t j = 0; j < i; ++j) {
    const double num = constraints[j].offset - constraints[j].normal.dot(x0), den = constraints[j].normal.dot(d);
    if (std::abs(den) <= kOrcaEps * constraints[j].normal.norm()) {
      if (num > kOrcaEps) return false;  // parallel and excluded
      continue;
    }
    if (den > 0) lo = std::max(lo, num / den);
    else hi = std::min(hi, num / den);
    if (lo > hi + kOrcaEps) return false;
  }
  if (lo > hi) lo = hi = 0.5 * (lo + hi);
  double t;
  if (objective == OrcaObjective::kNearest) {
    t = std::clamp((target - x0).dot(d), lo, hi);
  } else {
    const double slope = target.dot(d);
    t = slope > kOrcaEps ? hi : slope < -kOrcaEps ? lo : std::clamp((current - x0).dot(d), lo, hi);
  }
  *out = x0 + t * d;
  return true;
}

// The incremental program over constraints in order, inside D(0, max_speed).
bool SolveIncremental(OrcaPlanes constraints, double max_speed, OrcaObjective objective, const Vec2& target,
                      Vec2* x, size_t* failed) {
  Vec2 best = Vec2::Zero();
  if (objective == OrcaObjective::kDirection) {
    best = max_speed * target;
  } else {
    const double len = target.norm();
    best = len > max_speed ? Vec2(target * (max_speed / len)) : target;
  }
  for (size_t i = 0; i < constraints.size; ++i) {
    if (constraints[i].normal.dot(best) >= constraints[i].offset - kOrcaEps) continue;
    Vec2 next = best;
    if (!OptimumOnLine(constraints, i, max_speed, objective, target, best, &next)) {
      *x = best;
      if (failed) *failed = i;
      return false;
    }
    best = next;
  }
  *x = best;
  return true;
}

OrcaPlanes AllOf(const std::vector<OrcaHalfPlane>& planes) { return OrcaPlanes{planes.data(), planes.size()}; }

// The 3-D program over hard and soft (see SolveOrcaLinearProgram3), the
// hard ones feasible with the disk.
Vec2 SolveMinMaxViolation(OrcaPlanes hard, OrcaPlanes soft, double max_speed) {
  // Variables (v, d): minimise d subject to soft[j].Violation(v) <= d, the
  // hard half-planes and the disk. With soft[0] alone the optimum maximises
  // soft[0]'s normal; each later soft[i] that the optimum so far violates by
  // more than d is tight at the new optimum: d = soft[i].Violation(v), so v
  // maximises soft[i]'s normal subject to soft[j].Violation(v) <=
  // soft[i].Violation(v), j < i, i.e. (n_j - n_i) . v >= b_j - b_i.
  Vec2 x = Vec2::Zero();
  SolveIncremental(hard, max_speed, OrcaObjective::kDirection, soft[0].normal, &x, nullptr);
  double d = soft[0].Violation(x);
  thread_local std::vector<OrcaHalfPlane> plane;  // the hard half-planes, then the projected ones
  plane.assign(hard.data, hard.data + hard.size);
  for (size_t i = 1; i < soft.size; ++i) {
    if (soft[i].Violation(x) <= d + kOrcaEps) continue;
    plane.resize(hard.size);
    for (size_t j = 0; j < i; ++j)
      plane.push_back(OrcaHalfPlane{soft[j].normal - soft[i].normal, soft[j].offset - soft[i].offset});
    Vec2 next;
    // Infeasible only by rounding (the problem has an optimum): keep x.
    if (SolveIncremental(AllOf(plane), max_speed, OrcaObjective::kDirection, soft[i].normal, &next, nullptr)) {
      x = next;
      d = soft[i].Violation(x);
    }
  }
  return x;
}

}  // namespace

OrcaHalfPlane AgentHalfPlane(const OrcaAgent& a, const OrcaAgent& b, double time_horizon, double time_step) {
  const Vec2 p = b.position - a.position;  // B relative to A
  const Vec2 v = a.velocity - b.velocity;  // A relative to B (each side's v^opt: its velocity)
  const double r = a.radius + b.radius;
  const double dist2 = p.squaredNorm(), r2 = r * r;
  Vec2 u, n;  // u: from v to the nearest point of VO's boundary; n: VO's outward normal there
  // The truncated cone VO^tau (or, overlapping, the disk of one time step):
  // the cutoff disk D(p / t, r / t) and, past it, the two legs tangent to it.
  const double t = dist2 > r2 ? time_horizon : time_step;
  const Vec2 w = v - p / t;  // from the cutoff disk's centre to v
  const double w2 = w.squaredNorm(), wp = w.dot(p);
  if (dist2 <= r2 || (wp < 0 && wp * wp > r2 * w2)) {
    // Nearest the cutoff circle (always, when overlapping): the arc facing 0.
    const double wl = std::sqrt(w2);
    n = wl > 0 ? Vec2(w / wl) : dist2 > 0 ? Vec2(-p / std::sqrt(dist2)) : Vec2(1, 0);
    u = (r / t - wl) * n;
  } else {
    // Nearest a leg: the ray from 0 tangent to D(p, r) on v's side of p.
    const double leg = std::sqrt(dist2 - r2);
    Vec2 dir;
    if (OrcaCross(p, w) > 0) {  // left leg: p turned counter-clockwise by asin(r / |p|)
      dir = Vec2(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / dist2;
      n = Vec2(-dir.y(), dir.x());
    } else {
      dir = Vec2(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / dist2;
      n = Vec2(dir.y(), -dir.x());
    }
    u = v.dot(dir) * dir - v;
  }
  const double share = b.avoids ? 0.5 : 1.0;  // reciprocal: each of the pair takes half
  const Vec2 point = a.velocity + share * u;
  return OrcaHalfPlane{n, n.dot(point)};
}

OrcaHalfPlane SegmentHalfPlane(const OrcaAgent& a, const OrcaSegment& s, double time_horizon_obst, double time_step) {
  const Vec2 rel = NearestOnSegment(s, a.position) - a.position;
  const double d = rel.norm(), r = a.radius;
  if (d > r) {
    // VO^tau is the union of C / t over t <= tau, C the segment's r-capsule
    // around A; its point nearest 0 is C's nearest point over tau.
    const Vec2 n = -rel / d;
    return OrcaHalfPlane{n, -(d - r) / time_horizon_obst};
  }
  // Overlapping: leave the capsule within one step.
  Vec2 n;
  if (d > 0) {
    n = -rel / d;
  } else {
    const Vec2 along = s.b - s.a;
    n = along.squaredNorm() > 0 ? Vec2(Vec2(-along.y(), along.x()).normalized()) : Vec2(1, 0);
  }
  return OrcaHalfPlane{n, (r - d) / time_step};
}

bool SolveOrcaLinearProgram2(const std::vector<OrcaHalfPlane>& planes, double max_speed, const Vec2& preferred,
                             Vec2* v, size_t* failed) {
  return SolveIncremental(AllOf(planes), max_speed, OrcaObjective::kNearest, preferred, v, failed);
}

Vec2 SolveOrcaLinearProgram3(const std::vector<OrcaHalfPlane>& hard, const std::vector<OrcaHalfPlane>& soft,
                             double max_speed) {
  Vec2 x = Vec2::Zero();
  if (!SolveIncremental(AllOf(hard), max_speed, OrcaObjective::kNearest, Vec2::Zero(), &x, nullptr)) {
    std::vector<OrcaHalfPlane> all = hard;
    all.insert(all.end(), soft.begin(), soft.end());
    return SolveMinMaxViolation(OrcaPlanes{nullptr, 0}, AllOf(all), max_speed);
  }
  if (soft.empty()) return x;
  return SolveMinMaxViolation(AllOf(hard), AllOf(soft), max_speed);
}

double MaxViolation(const std::vector<OrcaHalfPlane>& planes, const Vec2& v) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const OrcaHalfPlane& h : planes) worst = std::max(worst, h.Violation(v));
  return worst;
}

std::vector<OrcaHalfPlane> OrcaHalfPlanes(const OrcaAgent& self, const std::vector<OrcaAgent>& agents,
                                          const std::vector<int>& neighbours, const std::vector<OrcaSegment>& segments,
                                          const OrcaParams& params, double time_step, size_t* static_count) {
  std::vector<OrcaHalfPlane> planes;
  planes.reserve(neighbours.size() + segments.size());
  const double reach = params.time_horizon_obst * self.max_speed + self.radius;
  for (const OrcaSegment& s : segments)
    if ((NearestOnSegment(s, self.position) - self.position).norm() < reach)
      planes.push_back(SegmentHalfPlane(self, s, params.time_horizon_obst, time_step));
  if (static_count) *static_count = planes.size();
  for (const int j : neighbours) planes.push_back(AgentHalfPlane(self, agents[j], params.time_horizon, time_step));
  return planes;
}

Vec2 OrcaVelocityFromHalfPlanes(const OrcaAgent& self, const std::vector<OrcaHalfPlane>& planes, size_t static_count) {
  Vec2 v;
  size_t failed = 0;
  if (SolveOrcaLinearProgram2(planes, self.max_speed, self.pref_velocity, &v, &failed)) return v;
  // The same as SolveOrcaLinearProgram3 over the two parts, without copies.
  // Failing among the static half-planes, they are infeasible together: all
  // count as relaxed.
  if (failed < static_count) return SolveMinMaxViolation(OrcaPlanes{nullptr, 0}, AllOf(planes), self.max_speed);
  const OrcaPlanes hard{planes.data(), static_count}, soft{planes.data() + static_count, planes.size() - static_count};
  return SolveMinMaxViolation(hard, soft, self.max_speed);
}

// nanoflann's view of the agents' positions, copied side by side (the
// agents' structs are ten times wider).
struct OrcaNeighbourIndex::Tree {
  struct Points {
    std::vector<double> xy;  // x0, y0, x1, y1, ...
    size_t kdtree_get_point_count() const { return xy.size() / 2; }
    double kdtree_get_pt(size_t i, size_t dim) const { return xy[2 * i + dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 2, size_t>;
  static Points Positions(const std::vector<OrcaAgent>& agents) {
    Points points;
    points.xy.reserve(2 * agents.size());
    for (const OrcaAgent& a : agents) points.xy.push_back(a.position.x()), points.xy.push_back(a.position.y());
    return points;
  }
  explicit Tree(const std::vector<OrcaAgent>& agents)
      : points(Positions(agents)), index(2, points, nanoflann::KDTreeSingleIndexAdaptorParams(8)) {}
  Points points;
  Index index;
};

OrcaNeighbourIndex::OrcaNeighbourIndex(const std::vector<OrcaAgent>& agents)
    : agents_(agents), tree_(std::make_unique<Tree>(agents)) {}
OrcaNeighbourIndex::~OrcaNeighbourIndex() = default;

namespace {

// A nanoflann result set: the k nearest points closer than a range, sorted
// by distance, then index (so the order is the same on every build); the
// tree prunes by the range from the start, not only once k are found.
class NearestWithinRange {
 public:
  NearestWithinRange(size_t k, double range2, std::vector<std::pair<double, int>>* out)
      : k_(k), range2_(range2), out_(out) {
    out_->clear();
  }
  bool full() const { return out_->size() == k_; }
  double worstDist() const { return full() ? out_->back().first : range2_; }
  bool addPoint(double dist2, size_t index) {
    if (dist2 >= worstDist()) return true;
    const std::pair<double, int> entry(dist2, static_cast<int>(index));
    if (full()) out_->pop_back();
    out_->insert(std::upper_bound(out_->begin(), out_->end(), entry), entry);
    return true;
  }

 private:
  size_t k_;
  double range2_;
  std::vector<std::pair<double, int>>* out_;
};

}  // namespace

void OrcaNeighbourIndex::Neighbours(int self, const OrcaParams& params, std::vector<int>* out) const {
  out->clear();
  if (params.max_neighbors <= 0 || agents_.size() < 2) return;
  // One more than max_neighbors: self is found too (at distance 0).
  thread_local std::vector<std::pair<double, int>> near;
  near.reserve(static_cast<size_t>(params.max_neighbors) + 1);
  NearestWithinRange result(static_cast<size_t>(params.max_neighbors) + 1,
                            params.neighbor_dist * params.neighbor_dist, &near);
  const Vec2& p = agents_[self].position;
  const double query[2] = {p.x(), p.y()};
  tree_->index.findNeighbors(result, query, nanoflann::SearchParams());
  for (const auto& [dist2, index] : near)
    if (index != self && static_cast<int>(out->size()) < params.max_neighbors) out->push_back(index);
}

std::vector<Vec2> OrcaVelocities(const std::vector<OrcaAgent>& agents, const std::vector<OrcaSegment>& segments,
                                 const OrcaParams& params, double time_step) {
  std::vector<Vec2> velocities(agents.size());
  const OrcaNeighbourIndex index(agents);
  std::vector<int> neighbours;
  for (size_t i = 0; i < agents.size(); ++i) {
    const OrcaAgent& self = agents[i];
    if (!self.avoids) {
      velocities[i] = self.velocity;
      continue;
    }
    index.Neighbours(static_cast<int>(i), params, &neighbours);
    size_t static_count = 0;
    const std::vector<OrcaHalfPlane> planes =
        OrcaHalfPlanes(self, agents, neighbours, segments, params, time_step, &static_count);
    velocities[i] = OrcaVelocityFromHalfPlanes(self, planes, static_count);
  }
  return velocities;
}

}  // namespace dynav
