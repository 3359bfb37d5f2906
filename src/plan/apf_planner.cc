#include "plan/apf_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "plan/heuristic.h"
#include "plan/path_tracker.h"

namespace dynav {
namespace {

// Smallest surface distance used in the repulsion term, so it stays finite.
constexpr double kMinRho = 0.05;
// cos(45 degrees): half-angle of the cone of "opposite" cells.
constexpr double kOppositeConeCos = 0.70710678118654752;

double GoalEstimate(const ApfParams& def, Cell from, Cell goal) {
  return def.heuristic == Heuristic::kEuclidean ? BaseHeuristic<Heuristic::kEuclidean>(goal.x - from.x, goal.y - from.y)
                                                : BaseHeuristic<Heuristic::kOctile>(goal.x - from.x, goal.y - from.y);
}

// Calls visit(index, centre) for every free cell B shades: the local scope
// (the cells reachable this tick) or, with shade: disk, every cell within
// influence_radius of the robot and within rho0 of a threat's surface.
template <typename Visit>
void ForShadedCells(const ApfParams& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, Visit visit) {
  const auto box = [&](int x0, int x1, int y0, int y1, auto inside) {
    x0 = std::max(0, x0), x1 = std::min(grid.width() - 1, x1);
    y0 = std::max(0, y0), y1 = std::min(grid.height() - 1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const int index = grid.Index(Cell{x, y});
        const Vec2 c = CellCentre(Cell{x, y});
        if (!grid.IsBlocked(index) && inside(c)) visit(index, c);
      }
  };
  if (def.shade == ApfShade::kScope) {
    const int v = robot.max_speed;
    box(robot.cell.x - v, robot.cell.x + v, robot.cell.y - v, robot.cell.y + v, [](const Vec2&) { return true; });
    return;
  }
  const Vec2 r = CellCentre(robot.cell);
  const auto disk = [&](const Vec2& centre, double radius, auto also) {
    box(static_cast<int>(std::floor(centre.x() - radius)), static_cast<int>(std::floor(centre.x() + radius)),
        static_cast<int>(std::floor(centre.y() - radius)), static_cast<int>(std::floor(centre.y() + radius)),
        [&](const Vec2& c) { return (c - centre).squaredNorm() <= radius * radius && also(c); });
  };
  disk(r, def.influence_radius, [](const Vec2&) { return true; });
  // The threats' repulsion disks, each cell once: skip those the influence
  // disk or an earlier threat's disk already visited.
  for (size_t i = 0; i < on_course.size(); ++i) {
    disk(on_course[i]->position, on_course[i]->radius + def.repulsion_radius, [&](const Vec2& c) {
      if ((c - r).squaredNorm() <= def.influence_radius * def.influence_radius) return false;
      for (size_t j = 0; j < i; ++j) {
        const double reach = on_course[j]->radius + def.repulsion_radius;
        if ((c - on_course[j]->position).squaredNorm() <= reach * reach) return false;
      }
      return true;
    });
  }
}

}  // namespace

bool OnCollisionCourse(const SensedObstacle& o, const Vec2& robot_centre, double influence_radius) {
  const Vec2 d = robot_centre - o.position;
  return d.dot(o.velocity) > 0.0 && d.norm() < influence_radius;
}

std::vector<Vec2> AwayFromThreats(const Vec2& robot_centre, const std::vector<const SensedObstacle*>& on_course) {
  std::vector<Vec2> away;
  away.reserve(on_course.size());
  for (const SensedObstacle* o : on_course) away.push_back((robot_centre - o->position).normalized());
  return away;
}

void ShapeRepulsion(const ApfParams& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, const std::vector<Vec2>& away,
                    CostLayer* cost) {
  const Vec2 robot_centre = CellCentre(robot.cell);
  // Algorithm 2's "opposite direction cost": the cells in an away cone are
  // cheaper than the rest. kRaise makes the rest dearer (every factor stays
  // at 1 or more and A*'s heuristic keeps its full strength); kLower makes
  // the away cells cheaper, as the paper words it.
  const bool raise = def.opposite_cost == ApfOppositeCost::kRaise;
  const float outside_factor = raise ? static_cast<float>(1.0 / def.opposite_discount) : 1.0f;
  const float inside_factor = raise ? 1.0f : static_cast<float>(def.opposite_discount);
  const double rho0 = def.repulsion_radius;
  ForShadedCells(def, grid, robot, on_course, [&](int index, const Vec2& c) {
    const Vec2 offset = c - robot_centre;
    bool in_away_cone = false;
    if (offset.x() != 0.0 || offset.y() != 0.0) {
      const double edge = kOppositeConeCos * offset.norm();
      for (const Vec2& a : away) in_away_cone = in_away_cone || offset.dot(a) >= edge;
    }
    float factor = in_away_cone ? inside_factor : outside_factor;
    // Repulsion near each threat, added on top.
    for (const SensedObstacle* o : on_course) {
      const double rho = std::max(kMinRho, (c - o->position).norm() - o->radius);
      if (rho >= rho0) continue;
      const double term = 1.0 / rho - 1.0 / rho0;
      factor = static_cast<float>(factor + def.repulsion_gain * term * term);
    }
    if (factor != 1.0f) cost->SetFactor(index, factor);
  });
}

Vec2 RepulsionForce(const ApfParams& def, const Vec2& robot_centre, Cell goal,
                    const std::vector<const SensedObstacle*>& on_course) {
  Vec2 force = (CellCentre(goal) - robot_centre);
  if (force.norm() > 0.0) force.normalize();
  for (const SensedObstacle* o : on_course) {
    const Vec2 d = robot_centre - o->position;
    const double rho = std::max(kMinRho, d.norm() - o->radius);
    if (rho >= def.repulsion_radius || d.norm() == 0.0) continue;
    force += def.repulsion_gain * (1.0 / rho - 1.0 / def.repulsion_radius) * d.normalized();
  }
  return force;
}

MoveCommand BestReachableMove(const PlanningGrid& grid, const RobotState& robot,
                              const std::function<double(Cell)>& score, bool eight_only) {
  MoveCommand best;
  double best_score = std::numeric_limits<double>::infinity();
  const int v = robot.max_speed;
  // Outer rings first: of equally good cells the farther wins (on the
  // straight line to the goal every cell has the same f = g + h).
  for (int ring = v; ring >= 1; --ring) {
    for (int dy = -ring; dy <= ring; ++dy) {
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
        // Sec. III.B's 8-node motion at full speed: v_max along each axis or none.
        if (eight_only && (ring != v || (dx != 0 && std::abs(dx) != v) || (dy != 0 && std::abs(dy) != v))) continue;
        const Cell c{robot.cell.x + dx, robot.cell.y + dy};
        if (!grid.Contains(c) || grid.IsBlocked(c) || !StraightMoveIsFree(grid, robot.cell, c, robot.radius)) continue;
        const double s = score(c);
        if (s < best_score - 1e-12) best_score = s, best = MoveCommand{dx, dy};
      }
    }
  }
  // The robot waits only when no cell around it is free: eq. (4) picks one of
  // the m reachable nodes, and staying would always score best on f = g + h.
  return best;
}

PlanOutput ApfPlanner::Plan(const PlanningGrid& grid, const RobotState& robot,
                            const std::vector<SensedObstacle>& obstacles, Cell goal,
                            CostLayer* cost) {
  cost->Reset();
  const Vec2 robot_centre = RobotCentre(robot);
  std::vector<const SensedObstacle*> on_course;
  for (const SensedObstacle& o : obstacles)
    if (OnCollisionCourse(o, robot_centre, params_.influence_radius)) on_course.push_back(&o);
  PlanOutput out = Decide(grid, robot, on_course, goal, cost);
  // A continuous robot tracks the path (or the chosen step) instead.
  if (robot.kinematics.continuous()) out.command = TrackPath(grid, robot, out.path);

  // Both overlays on every tick, so that the legend names them throughout.
  Overlay shaded{kRepulsionLabel, OverlayKind::kCells};
  for (int index : cost->touched())
    if (cost->Factor(index) != 1.0f) shaded.cells.push_back(grid.CellOf(index));
  Overlay course{kCollisionCourseLabel, OverlayKind::kDisks};
  for (const SensedObstacle* o : on_course) course.disks.push_back(OverlayDisk{o->position, o->radius});
  out.diagnostics.overlays = {std::move(shaded), std::move(course)};
  if (!on_course.empty()) out.diagnostics.counters.push_back(CounterIncrement{kRepulsionTicks});
  return out;
}

PlanOutput ApfPlanner::Decide(const PlanningGrid& grid, const RobotState& robot,
                              const std::vector<const SensedObstacle*>& on_course, Cell goal, CostLayer* cost) {
  if (on_course.empty()) return SearchAndMove(grid, robot, goal, cost);
  const Vec2 robot_centre = CellCentre(robot.cell);
  PlanOutput out;
  if (params_.repulsion == ApfRepulsion::kForce) {
    // Sec. II.A: the robot follows the field's gradient, the goal's pull plus
    // every threat's push, to the reachable cell that goes farthest along it.
    const Vec2 force = RepulsionForce(params_, robot_centre, goal, on_course);
    // The direction nearest the force; of two cells on it the farther.
    out.command = BestReachableMove(grid, robot,
                                    [&](Cell c) { return -(CellCentre(c) - robot_centre).normalized().dot(force); });
    out.path = {robot.cell, Cell{robot.cell.x + out.command.vx, robot.cell.y + out.command.vy}};
  } else {
    std::vector<Vec2> away;
    if (params_.opposite_of == ApfOppositeOf::kPath) {
      // "Opposite to the original path": against the first move of the path
      // A would take now, without the threats' costs.
      const PlanOutput original = SearchAndMove(grid, robot, goal, nullptr);
      const Vec2 step(original.command.vx, original.command.vy);
      if (step.norm() > 0.0) away.push_back(-step.normalized());
    }
    if (away.empty()) away = AwayFromThreats(robot_centre, on_course);
    ShapeRepulsion(params_, grid, robot, on_course, away, cost);
    if (params_.search == ApfSearch::kLocal) {
      // Eq. (4) over the local map: the reachable cell of least f = g + h,
      // g the straight step's length times the entered cell's factor.
      out.command = BestReachableMove(grid, robot, [&](Cell c) {
        const double g = (CellCentre(c) - robot_centre).norm() * cost->Factor(grid.Index(c));
        return g + GoalEstimate(params_, c, goal);
      }, params_.local_moves == ApfMoves::kEight);
      out.path = {robot.cell, Cell{robot.cell.x + out.command.vx, robot.cell.y + out.command.vy}};
    } else {
      out = SearchAndMove(grid, robot, goal, cost);
    }
  }
  return out;
}

void ApfParams::Visit(ParamVisitor& v) {
  constexpr double kNoMax = std::numeric_limits<double>::infinity();
  VisitHeuristic(v, &heuristic);
  v.Number("influence_radius", &influence_radius, 0, kNoMax, true);
  v.Number("repulsion_gain", &repulsion_gain, 0);
  v.Number("repulsion_radius", &repulsion_radius, 0, kNoMax, true);
  v.Number("opposite_discount", &opposite_discount, 0, 1, true);
  v.Choice("search", &search, {"grid", "local"});
  v.Choice("opposite_cost", &opposite_cost, {"raise", "lower"});
  v.Choice("opposite_of", &opposite_of, {"threat", "path"});
  v.Choice("repulsion", &repulsion, {"cost", "force"});
  v.Choice("shade", &shade, {"scope", "disk"});
  v.Choice("local_moves", &local_moves, {"all", "eight"});
}

namespace {
const PlannerRegistrar kApfRegistrar(RegistrationOf<ApfParams, ApfPlanner>("astar-apf", {ApfPlanner::kRepulsionTicks}));
}  // namespace

}  // namespace dynav
