// Algorithm B of the paper: algorithm A plus an artificial potential field
// that switches on only for obstacles on a collision course (paper sec. IV).
#pragma once

#include <functional>
#include <vector>

#include "plan/astar_planner.h"

namespace dynav {

// Algorithm B's readings of the paper where its text is open
// (docs/MODEL.md, "Algorithm B: the readings"). Each names the sentence it
// follows there.
enum class ApfSearch { kGrid, kLocal };         // full-grid A* / eq. (4) over the reachable cells
enum class ApfOppositeCost { kRaise, kLower };  // dearer non-opposite cells / cheaper opposite cells
enum class ApfOppositeOf { kThreat, kPath };    // away from the threat / against the original path
enum class ApfRepulsion { kCost, kForce };      // a cost layer / a force the robot follows
enum class ApfShade { kScope, kDisk };          // the local scope / the influence disk
enum class ApfMoves { kAll, kEight };           // every reachable cell / the 8 moves at v_max

// type: astar-apf's keys (docs/WORLD_FORMAT.md).
struct ApfParams final : PlannerParamsOf<ApfParams> {
  Heuristic heuristic = Heuristic::kEuclidean;
  double influence_radius = 8.0;  // collision-course test radius
  double repulsion_gain = 4.0;    // eta in eta (1/rho - 1/rho0)^2
  double repulsion_radius = 6.0;  // rho0: repulsion reaches this far from the obstacle
  // Cost of the away cells relative to the rest of the robot's surroundings, (0, 1].
  double opposite_discount = 0.5;
  ApfSearch search = ApfSearch::kLocal;
  ApfOppositeCost opposite_cost = ApfOppositeCost::kRaise;
  ApfOppositeOf opposite_of = ApfOppositeOf::kThreat;
  ApfRepulsion repulsion = ApfRepulsion::kCost;
  ApfShade shade = ApfShade::kScope;
  ApfMoves local_moves = ApfMoves::kEight;  // the cells search: local chooses from
  void Visit(ParamVisitor& v) override;
};

class ApfPlanner : public AstarPlanner {
 public:
  explicit ApfPlanner(const PlannerDef& def) : ApfPlanner(def.Params<ApfParams>()) {}
  explicit ApfPlanner(const ApfParams& params) : AstarPlanner(params.heuristic), params_(params) {}
  PlanOutput Plan(const PlanningGrid& grid, const RobotState& robot,
                  const std::vector<SensedObstacle>& obstacles, Cell goal,
                  CostLayer* cost) override;

  // The counter of the ticks in which the repulsion was on, and the labels of
  // the overlays: the cells it shaded and the obstacles on a collision course.
  static constexpr const char* kRepulsionTicks = "repulsion_ticks";
  static constexpr const char* kRepulsionLabel = "repulsion";
  static constexpr const char* kCollisionCourseLabel = "on course";

 private:
  // The command for the threats on_course (none: A's).
  PlanOutput Decide(const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, Cell goal, CostLayer* cost);

  const ApfParams params_;
};

// Whether obstacle o is on a collision course with a robot at robot_centre:
// it moves towards the robot (d . v > 0 with d = robot - obstacle) and is
// closer than influence_radius.
bool OnCollisionCourse(const SensedObstacle& o, const Vec2& robot_centre, double influence_radius);

// The unit vectors from each threat's centre to the robot's.
std::vector<Vec2> AwayFromThreats(const Vec2& robot_centre, const std::vector<const SensedObstacle*>& on_course);

// Shapes cost for the obstacles on a collision course (docs/MODEL.md,
// "Algorithm B"), over the local scope (the cells the robot can reach this
// tick: the paper's green shading "in the MR's local scope", sec. VII) or,
// with shade: disk, the influence disk and the threats' repulsion disks.
// There, cells inside an away cone (90 degrees around each of away) cost
// opposite_discount times the rest: with opposite_cost: raise the rest cost
// 1 / opposite_discount, with lower the away cells cost opposite_discount;
// and cells within repulsion_radius of an obstacle's surface gain
// repulsion_gain (1/rho - 1/rho0)^2.
void ShapeRepulsion(const ApfParams& def, const PlanningGrid& grid, const RobotState& robot,
                    const std::vector<const SensedObstacle*>& on_course, const std::vector<Vec2>& away,
                    CostLayer* cost);

// repulsion: force. The field the robot follows: the unit pull towards the
// goal plus, for each threat whose surface is closer than repulsion_radius,
// repulsion_gain (1/rho - 1/rho0) along the threat-to-robot direction.
Vec2 RepulsionForce(const ApfParams& def, const Vec2& robot_centre, Cell goal,
                    const std::vector<const SensedObstacle*>& on_course);

// The move to the reachable cell (Chebyshev distance <= max_speed, free, a
// straight move free of blocked cells) of least score; of equal scores the
// farther cell; (0, 0) only when no cell around the robot is free. With
// eight_only, only the 8 cells max_speed away along an axis or a diagonal.
MoveCommand BestReachableMove(const PlanningGrid& grid, const RobotState& robot,
                              const std::function<double(Cell)>& score, bool eight_only = false);

}  // namespace dynav
