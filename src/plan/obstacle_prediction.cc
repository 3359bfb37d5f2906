#include "plan/obstacle_prediction.h"

#include <cmath>

namespace dynav {
namespace {

// One straight step of dt with a mirror reflection off each border the disk
// would cross.
void StepInArena(double width, double height, double r, double dt, Vec2* p, Vec2* v) {
  *p += *v * dt;
  const double lim[2] = {width - r, height - r};
  for (int a = 0; a < 2; ++a) {
    if ((*p)[a] < r && (*v)[a] < 0.0) (*p)[a] = 2.0 * r - (*p)[a], (*v)[a] = -(*v)[a];
    if ((*p)[a] > lim[a] && (*v)[a] > 0.0) (*p)[a] = 2.0 * lim[a] - (*p)[a], (*v)[a] = -(*v)[a];
  }
}

// Against static cells: an axis whose motion alone would make the disk
// overlap a cell flips; if the disk still would, it turns back.
void BounceOffCells(const ArenaDef& arena, double r, double dt, const Vec2& from, Vec2* p, Vec2* v) {
  if (!arena.DiskOverlapsBlocked(*p, r)) return;
  Vec2 w = *v;
  if (arena.DiskOverlapsBlocked(Vec2(from.x() + v->x() * dt, from.y()), r)) w.x() = -w.x();
  if (arena.DiskOverlapsBlocked(Vec2(from.x(), from.y() + v->y() * dt), r)) w.y() = -w.y();
  if (w == *v || arena.DiskOverlapsBlocked(from + w * dt, r)) w = -*v;
  *v = w;
  *p = from + w * dt;
  if (arena.DiskOverlapsBlocked(*p, r)) *p = from;
}

// Elastic collisions between the predicted disks (mass ~ r^2, as Box2D's
// density-1 disks), resolved when two overlap while closing.
void CollideDisks(const std::vector<double>& radii, const std::vector<Vec2>& p, std::vector<Vec2>* v) {
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = i + 1; j < p.size(); ++j) {
      const Vec2 d = p[i] - p[j];
      const double reach = radii[i] + radii[j];
      const double dd = d.squaredNorm();
      if (dd >= reach * reach || dd <= 0.0) continue;
      const Vec2 n = d / std::sqrt(dd);
      const double closing = ((*v)[i] - (*v)[j]).dot(n);
      if (closing >= 0.0) continue;
      const double mi = radii[i] * radii[i], mj = radii[j] * radii[j];
      (*v)[i] -= (2.0 * mj / (mi + mj) * closing) * n;
      (*v)[j] += (2.0 * mi / (mi + mj) * closing) * n;
    }
  }
}

}  // namespace

ObstacleFuture PredictObstacles(const std::vector<SensedObstacle>& sensed, const ArenaDef& arena,
                                int substeps, int ticks) {
  ObstacleFuture future;
  future.substeps = substeps;
  std::vector<Vec2> p, v, centres;
  for (const SensedObstacle& o : sensed) {
    future.radii.push_back(o.radius);
    p.push_back(o.position);
    v.push_back(o.velocity);
  }
  future.positions.reserve(sensed.size() * (static_cast<size_t>(ticks) * substeps + 1));
  future.AddBoundary(p);
  const double dt = 1.0 / substeps;
  for (int b = 0; b < ticks * substeps; ++b) {
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 from = p[i];
      StepInArena(arena.width, arena.height, future.radii[i], dt, &p[i], &v[i]);
      if (!arena.blocked.empty()) BounceOffCells(arena, future.radii[i], dt, from, &p[i], &v[i]);
    }
    CollideDisks(future.radii, p, &v);
    future.AddBoundary(p);
  }
  return future;
}

Overlay PredictedPathsOverlay(const ObstacleFuture& future, const std::vector<SensedObstacle>& sensed, int horizon) {
  Overlay predicted{"predicted", OverlayKind::kPaths};
  predicted.paths.resize(sensed.size());
  for (int i = 0; i < future.count(); ++i) {
    predicted.paths[i].end_radius = sensed[i].radius;
    for (int t = 0; t <= horizon; ++t) predicted.paths[i].points.push_back(future.At(t * future.substeps, i));
  }
  return predicted;
}

}  // namespace dynav
