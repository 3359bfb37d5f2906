#include "plan/state_lattice.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

#include "collision/robot_motion.h"

namespace dynav {
namespace {

constexpr double kLatticePi = 3.141592653589793;
// Lattice controls keep the limits more tightly than the simulator asks
// (1e-9 relative), so that the simulator accepts every one.
constexpr double kLatticeSlack = 1e-10;
// Culling keeps an obstacle whose centre could come within this of contact.
constexpr double kCullSlack = 1e-6;
// A cell's points lie within this of its centre.
constexpr double kHalfDiagonal = 0.7071067811865476;
// The lattice's size, whatever the limits: at most 15 speeds above 0 (times
// 16 directions, holonomic; times 15 turn rates, unicycle), so a state has
// at most a few hundred controls to try.
constexpr int kMaxSpeedLevels = 15;
constexpr int kMaxTurnLevels = 7;
constexpr int kMaxHeadingBins = 256;

// The distance from p to the segment a-b.
double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 u = b - a;
  const double l2 = u.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(u) / l2, 0.0, 1.0) : 0.0;
  return (p - a - t * u).norm();
}

bool WithinLimit(double value, double limit) { return value <= limit * (1 + kLatticeSlack); }

}  // namespace

StateLattice::StateLattice(const WorldDef& world, const LatticeOptions& options)
    : kinematics_(world.robot.kinematics),
      arena_(world.arena),
      radius_(world.robot.radius),
      goal_centre_(CellCentre(world.robot.goal)),
      goal_(world.robot.goal),
      goal_tolerance_(world.robot.EffectiveGoalTolerance()),
      geodesic_(world.arena, goal_centre_, std::max(goal_tolerance_, kHalfDiagonal)),
      options_(options) {
  assert(kinematics_.continuous());
  const KinematicsDef& k = kinematics_;
  // Speeds 0, dv, ..., max_speed with dv <= max_accel, but at most
  // kMaxSpeedLevels of them above 0: a robot far faster than its
  // acceleration (max_speed 10, max_accel 0.01) plans only up to
  // kMaxSpeedLevels dv, so that the controls stay few enough to search.
  const int levels = std::max(1, static_cast<int>(std::min(1e6, std::ceil(k.max_speed / k.max_accel - 1e-9))));
  const double dv = k.max_speed / levels;
  const int speeds = std::min(levels, kMaxSpeedLevels);
  if (k.model == RobotModel::kHolonomic) {
    controls_.push_back(LatticeControl{});
    const int n = std::max(4, options.directions);
    for (int j = 1; j <= speeds; ++j)
      for (int d = 0; d < n; ++d) {
        const double a = 2 * kLatticePi * d / n;
        controls_.push_back(LatticeControl{j * dv * Vec2(std::cos(a), std::sin(a)), 0.0, 0.0});
      }
  } else {
    // Heading bins no wider than one tick's turn-rate change or turn rate,
    // and turn rates multiples of the bin: headings stay on their bins. At
    // most kMaxHeadingBins bins and kMaxTurnLevels turn rates each way: below
    // a max_alpha of 2 pi / kMaxHeadingBins the lattice cannot turn (no
    // turn rate but 0 is reachable from 0), above kMaxTurnLevels bins a tick
    // it turns no faster than that.
    const double step = std::min(k.max_alpha, k.max_omega);
    int n = std::max(4, options.directions);
    while (n + 4 <= kMaxHeadingBins && 2 * kLatticePi / n > step * (1 + 1e-12)) n += 4;
    heading_bin_ = 2 * kLatticePi / n;
    const int turns = std::min(kMaxTurnLevels, static_cast<int>(std::floor(k.max_omega / heading_bin_ + 1e-9)));
    for (int j = 0; j <= speeds; ++j)
      for (int w = -turns; w <= turns; ++w) controls_.push_back(LatticeControl{Vec2::Zero(), j * dv, w * heading_bin_});
  }
  // Bins narrower than the shortest move over sqrt 2 (a move of dv; the
  // unicycle's chord at its sharpest turn is dv sinc(max_omega / 2)): a
  // state that moved never shares its bins with one that waited where it
  // started. With moves of 0.1 in bins of 0.25, C's plans began with a
  // wait, and a robot at rest waited for good, replanning the same plan.
  double shortest = dv;
  if (k.model == RobotModel::kUnicycle) shortest *= std::sin(0.5 * k.max_omega) / (0.5 * k.max_omega);
  position_bin_ = std::min(options.position_bin, shortest / std::sqrt(2.0));
  successors_.resize(controls_.size());
  for (size_t c = 0; c < controls_.size(); ++c) {
    LatticePose after;
    after.velocity = controls_[c].velocity;
    after.speed = controls_[c].speed;
    after.omega = controls_[c].omega;
    successors_[c] = ControlsAfter(after);
  }
  is_static_ = [this](int x, int y) { return arena_.IsBlocked(Cell{x, y}); };
  BuildCostToGo();
}

LatticePose StateLattice::PoseOf(const RobotState& robot) {
  LatticePose pose;
  pose.position = robot.position;
  if (robot.kinematics.model == RobotModel::kHolonomic) {
    pose.velocity = robot.velocity;
  } else {
    pose.heading = robot.heading;
    pose.speed = robot.speed;
    pose.omega = robot.omega;
  }
  return pose;
}

bool StateLattice::Keeps(const LatticePose& pose, const LatticeControl& next) const {
  const KinematicsDef& k = kinematics_;
  if (k.model == RobotModel::kHolonomic)
    return WithinLimit(next.velocity.norm(), k.max_speed) &&
           WithinLimit((next.velocity - pose.velocity).norm(), k.max_accel);
  return WithinLimit(std::abs(next.speed), k.max_speed) && WithinLimit(std::abs(next.omega), k.max_omega) &&
         WithinLimit(std::abs(next.speed - pose.speed), k.max_accel) &&
         WithinLimit(std::abs(next.omega - pose.omega), k.max_alpha);
}

std::vector<int> StateLattice::ControlsAfter(const LatticePose& pose) const {
  std::vector<int> out;
  for (size_t c = 0; c < controls_.size(); ++c)
    if (Keeps(pose, controls_[c])) out.push_back(static_cast<int>(c));
  return out;
}

MoveCommand StateLattice::CommandOf(int c) const { return CommandFor(controls_[c]); }

MoveCommand StateLattice::CommandFor(const LatticeControl& u) const {
  return kinematics_.model == RobotModel::kHolonomic ? MoveCommand::Velocity(u.velocity)
                                                     : MoveCommand::Twist(u.speed, u.omega);
}

MoveCommand StateLattice::BrakeCommand(const LatticePose& pose) const {
  const KinematicsDef& k = kinematics_;
  if (k.model == RobotModel::kHolonomic) {
    const double s = pose.velocity.norm();
    if (s <= k.max_accel) return MoveCommand::Velocity(Vec2::Zero());
    return MoveCommand::Velocity(pose.velocity * ((s - k.max_accel) / s));
  }
  const auto toward_zero = [](double x, double by) { return x > 0 ? std::max(0.0, x - by) : std::min(0.0, x + by); };
  return MoveCommand::Twist(toward_zero(pose.speed, k.max_accel), toward_zero(pose.omega, k.max_alpha));
}

// A lattice pose as the simulator's robot state, so that primitives move
// by the simulator's own motion (ContinuousPath, FinishContinuousMove) and
// a replayed plan passes through the same doubles.
RobotState StateLattice::RobotAt(const LatticePose& pose) const {
  RobotState robot;
  robot.kinematics = kinematics_;
  robot.position = pose.position;
  robot.heading = pose.heading;
  robot.velocity = pose.velocity;
  robot.speed = pose.speed;
  robot.omega = pose.omega;
  return robot;
}

Arc StateLattice::PathOf(const LatticePose& pose, const LatticeControl& u) const {
  return ContinuousPath(RobotAt(pose), CommandFor(u));
}

LatticePose StateLattice::EndOf(const Arc& path, const LatticeControl& u) const {
  RobotState robot = RobotAt(LatticePose{});
  FinishContinuousMove(path, CommandFor(u), &robot);
  LatticePose end;
  end.position = robot.position;
  if (kinematics_.model == RobotModel::kHolonomic) {
    end.velocity = robot.velocity;
  } else {  // the unicycle's velocity is not part of its lattice pose
    end.heading = robot.heading;
    end.speed = robot.speed;
    end.omega = robot.omega;
  }
  return end;
}

bool StateLattice::StaticMoveIsFree(const Arc& path) const { return StaticMoveIsFree(path, path.At(1.0)); }

bool StateLattice::StaticMoveIsFree(const Arc& path, const Vec2& end) const {
  const double reach = std::abs(path.speed) + radius_;
  const Vec2& p = path.start;
  if (arena_.blocked.empty() && p.x() - reach > 0.0 && p.y() - reach > 0.0 && p.x() + reach < arena_.width &&
      p.y() + reach < arena_.height)
    return true;  // the disk stays inside the border by more than nothing
  // A move that ends with the centre in one of SweepArcStatic's open border
  // boxes hits the border (the sweep's verdict, found with one point: fast
  // robots in small arenas make most moves such).
  if (end.x() < radius_ || end.y() < radius_ || end.x() > arena_.width - radius_ || end.y() > arena_.height - radius_)
    return false;
  return !SweepArcStatic(path, radius_, arena_.width, arena_.height, is_static_).hit;
}

void StateLattice::NearObstacles(const ObstacleFuture& future, const Vec2& from, int tick, double margin,
                                 std::vector<int>* near) const {
  // Over the whole tick the robot stays within max_speed of from (an arc is
  // no longer than its speed), the obstacle within its travel of its start.
  near->clear();
  const int s_count = future.substeps;
  for (int i = 0; i < future.count(); ++i) {
    const double contact = future.radii[i] + radius_ + margin;
    const Vec2& b = future.At(tick * s_count, i);
    double travel = 0.0;
    for (int s = 0; s < s_count; ++s)
      travel += (future.At(tick * s_count + s + 1, i) - future.At(tick * s_count + s, i)).norm();
    if ((from - b).norm() < contact + kinematics_.max_speed * (1 + kLatticeSlack) + travel + kCullSlack)
      near->push_back(i);
  }
}

bool StateLattice::ObstacleMoveIsFree(const ObstacleFuture& future, const Arc& path, int tick,
                                      double margin) const {
  std::vector<int> near;
  NearObstacles(future, path.start, tick, margin, &near);
  return ObstacleMoveIsFree(future, path, tick, margin, near);
}

bool StateLattice::ObstacleMoveIsFree(const ObstacleFuture& future, const Arc& path, int tick, double margin,
                                      const std::vector<int>& near) const {
  const int s_count = future.substeps;
  // The simulator's pieces (src/sim/simulation.cc, AdvanceContinuous).
  constexpr int kMaxPieces = 16;
  Arc pieces[kMaxPieces];
  if (near.empty()) return true;
  for (int s = 0; s < std::min(s_count, kMaxPieces); ++s)
    pieces[s] = path.Piece(double(s) / s_count, double(s + 1) / s_count);
  // Overlapping at a piece's start: SweepArcCircle's verdict too (its first
  // sample is t = 0); at the move's end too (the last piece's sweep, whose
  // conservative advancement cannot step past t = 1 while the distance
  // there is below contact). Tested for every piece and obstacle before any
  // sweep: most moves that hit overlap at some substep's boundary, and
  // this halves C's tick.
  const int last = std::min(s_count, kMaxPieces) - 1;
  const Vec2 end = pieces[last].At(1.0);  // as the last piece's sweep samples it
  for (int i : near) {
    const double contact = future.radii[i] + radius_ + margin, contact2 = contact * contact;
    for (int s = 0; s < std::min(s_count, kMaxPieces); ++s)
      if ((pieces[s].start - future.At(tick * s_count + s, i)).squaredNorm() < contact2) return false;
    if ((end - future.At(tick * s_count + last + 1, i)).squaredNorm() < contact2) return false;
  }
  for (int i : near) {
    const double contact = future.radii[i] + radius_ + margin;
    for (int s = 0; s < s_count; ++s) {
      const Arc piece = s < kMaxPieces ? pieces[s] : path.Piece(double(s) / s_count, double(s + 1) / s_count);
      const Vec2& b0 = future.At(tick * s_count + s, i);
      const Vec2& b1 = future.At(tick * s_count + s + 1, i);
      // The piece stays within its length of its start and the obstacle on
      // its segment: farther apart than contact by that, no contact.
      if (DistanceToSegment(piece.start, b0, b1) >= contact + std::abs(piece.speed) + kCullSlack) continue;
      if (s >= kMaxPieces && (piece.start - b0).squaredNorm() < contact * contact) return false;
      if (!ArcProvablyClear(piece, b0, b1, contact) && SweepArcCircle(piece, b0, b1, contact).hit) return false;
    }
  }
  return true;
}

bool StateLattice::MoveIsFree(const ObstacleFuture& future, const Arc& path, int tick, double margin) const {
  return StaticMoveIsFree(path) && ObstacleMoveIsFree(future, path, tick, margin);
}

bool StateLattice::IsGoal(const Vec2& position) const {
  return CellAt(position) == goal_ || (position - goal_centre_).norm() < goal_tolerance_;
}

void StateLattice::BuildCostToGo() {
  const int w = arena_.width, h = arena_.height;
  const float inf = std::numeric_limits<float>::infinity();
  cost_to_go_.assign(static_cast<size_t>(w) * h, inf);
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (!arena_.IsBlocked(Cell{x, y}) && IsGoal(CellCentre(Cell{x, y})))
        cost_to_go_[y * w + x] = 0.0f, open.push({0.0f, y * w + x});
  const auto free = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && !arena_.IsBlocked(Cell{x, y}); };
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (d > cost_to_go_[index]) continue;
    const int x = index % w, y = index / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (!free(x + dx, y) || !free(x, y + dy))) continue;  // no corner cutting
        const float nd = d + (dx != 0 && dy != 0 ? 1.41421356f : 1.0f);
        float& slot = cost_to_go_[(y + dy) * w + x + dx];
        if (nd < slot) slot = nd, open.push({nd, (y + dy) * w + x + dx});
      }
  }
}

float StateLattice::CostToGo(const Vec2& position) const {
  const Cell c = CellAt(position);
  if (!arena_.Contains(c)) return std::numeric_limits<float>::infinity();
  return cost_to_go_[static_cast<size_t>(c.y) * arena_.width + c.x];
}

// The fewest ticks in which the centre can get `distance` nearer the goal
// from pose: along the goal's direction e the progress of tick k = 1, 2, ...
// is at most min(max_speed, s0 + k max_accel), with s0 the last velocity's
// component along e (holonomic) or the last speed's size (unicycle; a chord is no
// longer than its arc), since a tick's command changes by at most max_accel
// and is no faster than max_speed (the limits' slack included).
int StateLattice::RampTicks(const LatticePose& pose, double distance) const {
  if (distance <= 0.0) return 0;
  const double v_max = kinematics_.max_speed * (1 + 1e-9), a = kinematics_.max_accel * (1 + 1e-9);
  double s = std::abs(pose.speed);  // unicycle: |v_k| <= |v_0| + k max_accel
  if (kinematics_.model == RobotModel::kHolonomic) {
    const Vec2 e = goal_centre_ - pose.position;
    s = e.norm() > 0.0 ? pose.velocity.dot(e) / e.norm() : pose.velocity.norm();
  }
  int ticks = 0;
  double progress = 0.0;
  while (s + a < v_max) {  // still speeding up; a few ticks at most
    s += a;
    progress += s;
    ++ticks;
    if (progress >= distance) return ticks;
  }
  return ticks + static_cast<int>(std::ceil((distance - progress) / v_max - 1e-9));
}

double StateLattice::Heuristic(const LatticePose& pose, bool exact) {
  const Vec2& position = pose.position;
  const double d = (position - goal_centre_).norm();
  if (exact) {
    // The goal region (the goal cell, and the open disk of the tolerance)
    // lies within max(tolerance, sqrt(2) / 2) of the goal's centre, so the
    // centre must get the straight line less that nearer the goal
    // (RampTicks), and its path is at least the shortest path around the
    // static cells (GeodesicBound: the centre keeps off the blocked squares,
    // by its radius even, and any corner it cuts the any-angle path may cut
    // too), at most max_speed a tick (an arc is no longer than its speed).
    // Both are lower bounds on the ticks left.
    const double straight = d - std::max(goal_tolerance_, kHalfDiagonal);
    const double around = std::ceil(geodesic_.LowerBound(position) / kinematics_.max_speed - 1e-9);
    return std::max<double>(RampTicks(pose, straight), around);
  }
  // The 8-connected cost-to-go overstates a straight line by up to
  // 1 / cos(pi / 8) (at 22.5 degrees); scaled down by that, the search does
  // not prefer the grid's directions, and the map's walls still count.
  const float ctg = CostToGo(position);
  if (!std::isfinite(ctg)) return (1e6 + d) / kinematics_.max_speed;
  return std::max(d, ctg * 0.9238795325112867) / kinematics_.max_speed;
}

StateLattice::Key StateLattice::KeyOf(const LatticePose& pose, int control, int depth, double heading0) const {
  Key key{static_cast<std::int64_t>(std::floor(pose.position.x() / position_bin_)),
          static_cast<std::int64_t>(std::floor(pose.position.y() / position_bin_)), 0, control, depth};
  if (kinematics_.model == RobotModel::kUnicycle) {
    const int n = static_cast<int>(std::lround(2 * kLatticePi / heading_bin_));
    key.heading = static_cast<std::int32_t>(((std::lround(WrapAngle(pose.heading - heading0) / heading_bin_) % n) + n) % n);
  }
  return key;
}

std::size_t StateLattice::KeyHash::operator()(const Key& k) const {
  // The fields folded together, then splitmix64's finaliser.
  std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
  for (const std::uint64_t v : {static_cast<std::uint64_t>(k.y), static_cast<std::uint64_t>(k.heading),
                                static_cast<std::uint64_t>(k.control), static_cast<std::uint64_t>(k.depth)}) {
    h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  }
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

LatticePlan StateLattice::Search(const ObstacleFuture& future, const LatticeQuery& query,
                                 const FutureExtender& extend) {
  LatticePlan plan;
  std::vector<Node> nodes;
  nodes.reserve(static_cast<size_t>(std::min(query.max_expansions, 1 << 16)) * 4);
  nodes.push_back(Node{query.start, -1, -1, 0, 0.0, Heuristic(query.start, query.exact)});
  nodes[0].f = query.weight * nodes[0].h;
  std::vector<int> near;
  // Open list: least f first, then the deeper (the arrival is as early and
  // the node nearer its end); or the deeper first (LatticeQuery::deepest_first).
  struct Entry {
    double f;
    int depth;
    int node;
  };
  const bool deepest_first = query.deepest_first;
  const auto worse = [deepest_first](const Entry& a, const Entry& b) {
    if (deepest_first && a.depth != b.depth) return a.depth < b.depth;
    if (a.f != b.f) return a.f > b.f;
    return a.depth < b.depth;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> open(worse);
  std::unordered_set<Key, KeyHash> seen;
  seen.reserve(4096);
  int end = -1;            // the plan's last node, when a terminal one was taken
  int best = 0;            // the deepest node, least cost-to-go among them
  float best_ctg = CostToGo(query.start.position);
  bool reached = IsGoal(query.start.position);
  if (!reached) open.push({nodes[0].f, 0, 0});
  int covered = future.ticks();
  while (!open.empty()) {
    const int n = open.top().node;
    open.pop();
    const Node node = nodes[n];
    const bool terminal = IsGoal(node.pose.position) || (!query.exact && node.depth == query.horizon);
    if (n != 0 && terminal) {
      reached = IsGoal(node.pose.position);
      end = n;
      break;
    }
    if (node.depth >= query.horizon) continue;
    if (plan.expanded >= query.max_expansions) {
      plan.complete = false;
      break;
    }
    ++plan.expanded;
    const int tick = query.start_tick + node.depth;
    if (covered < tick + 1 && extend) {
      extend(tick + 1);
      covered = future.ticks();
    }
    if (covered < tick + 1) continue;
    const std::vector<int> root_controls = n == 0 ? ControlsAfter(node.pose) : std::vector<int>{};
    const std::vector<int>& next = n == 0 ? root_controls : successors_[node.control];
    NearObstacles(future, node.pose.position, tick, query.margin, &near);
    for (int c : next) {
      const Arc path = PathOf(node.pose, controls_[c]);
      const LatticePose pose = EndOf(path, controls_[c]);
      const Key key = KeyOf(pose, c, node.depth + 1, query.start.heading);
      if (seen.count(key) != 0 || !StaticMoveIsFree(path, pose.position) ||
          !ObstacleMoveIsFree(future, path, tick, query.margin, near))
        continue;
      seen.insert(key);
      const double h = Heuristic(pose, query.exact);
      nodes.push_back(Node{pose, n, c, node.depth + 1, node.depth + 1 + query.weight * h, h});
      const int m = static_cast<int>(nodes.size()) - 1;
      const float ctg = CostToGo(pose.position);
      if (nodes[m].depth > nodes[best].depth || (nodes[m].depth == nodes[best].depth && ctg < best_ctg))
        best = m, best_ctg = ctg;
      open.push({nodes[m].f, nodes[m].depth, m});
    }
  }
  if (end < 0) end = reached ? 0 : best;
  plan.reached = reached;
  plan.ticks = nodes[end].depth;
  plan.poses.assign(plan.ticks + 1, LatticePose{});
  plan.commands.assign(plan.ticks, MoveCommand{});
  for (int n = end; n >= 0; n = nodes[n].parent) {
    plan.poses[nodes[n].depth] = nodes[n].pose;
    if (nodes[n].parent >= 0) plan.commands[nodes[n].depth - 1] = CommandOf(nodes[n].control);
  }
  return plan;
}

}  // namespace dynav
