// Optimal reciprocal collision avoidance (ORCA): J. van den Berg, S. J. Guy,
// M. Lin and D. Manocha, "Reciprocal n-body collision avoidance", Robotics
// Research (ISRR 2009), Springer 2011. Written from the paper.
//
// Pure geometry: agents are disks with a velocity and a preferred velocity,
// static obstacles are line segments; nothing here knows dynav's planners,
// grids or worlds, so that a crowd of agents can use it as well as the robot.
//
// Units: any length unit and any time unit, used consistently. Positions and
// radii are lengths, velocities lengths per time unit, the time horizons and
// the time step are in time units. dynav's planner calls it with cells and
// ticks (time step 1).
//
// Every velocity set here is a half-plane {v : normal . v >= offset} with a
// unit normal: the paper's ORCA_A|B^tau, written with the normal n at the
// point v_A^opt + u (or v_opt + u/2), offset = n . that point.
#pragma once

#include <memory>
#include <vector>

#include "dynav/geometry.h"
#include "plan/line_segment.h"

namespace dynav {

struct OrcaAgent {
  Vec2 position = Vec2::Zero();       // p_A
  Vec2 velocity = Vec2::Zero();       // v_A, the current velocity (ORCA's v_A^opt)
  Vec2 pref_velocity = Vec2::Zero();  // v_A^pref
  double radius = 0.5;                // r_A
  double max_speed = 1.0;             // v_A^max: the new velocity lies in D(0, max_speed)
  // True: the agent runs ORCA itself, so a pair of avoiding agents each take
  // half of the avoidance (u/2, the paper's reciprocity). False: a passive
  // disk that keeps its velocity (a ballistic obstacle); an agent avoiding it
  // takes the whole of u, and no velocity is computed for it.
  bool avoids = true;
};

// A static obstacle's edge: a LineSegment, solid on both sides.
using OrcaSegment = LineSegment;

// The paper's parameters; the defaults are those of its 250-agent circle.
struct OrcaParams {
  double neighbor_dist = 15.0;     // only agents whose centres are closer count
  int max_neighbors = 10;          // of those, at most this many, nearest first
  double time_horizon = 10.0;      // tau: collision-free for this long against agents
  double time_horizon_obst = 10.0; // tau for static obstacles
};

struct OrcaHalfPlane {
  Vec2 normal = Vec2(1, 0);  // unit
  double offset = 0.0;       // permitted: normal . v >= offset
  // How far v lies outside (negative inside): the paper's distance to the line.
  double Violation(const Vec2& v) const { return offset - normal.dot(v); }
};

// ORCA_A|B^tau. B's share of the avoidance is half when B avoids too, none
// when B is passive (A then takes all of u). When the disks already overlap,
// the velocity obstacle is that of one time_step (the paper's remedy: get
// apart within the next step).
OrcaHalfPlane AgentHalfPlane(const OrcaAgent& a, const OrcaAgent& b, double time_horizon, double time_step);

// ORCA_A|O^tau of a segment, not reciprocal: with v^opt = 0 (so that the
// half-plane always holds 0 while A is clear of the segment) it is bounded by
// the tangent of VO_A|O^tau at its point nearest 0, which is the point of the
// segment's r_A-capsule nearest A, divided by time_horizon_obst. Overlapping
// the capsule already: A is to leave it within one time_step.
OrcaHalfPlane SegmentHalfPlane(const OrcaAgent& a, const OrcaSegment& s, double time_horizon_obst, double time_step);

// The paper's 2-D linear program: the velocity nearest preferred inside the
// disk D(0, max_speed) and every half-plane, by the incremental algorithm
// (the half-planes in the given order; when the optimum so far leaves one,
// the new optimum lies on its line, a 1-D problem). Returns true and sets *v
// when the program is feasible; else false, with *v the optimum of the
// half-planes before the first that made it infeasible, and *failed that
// half-plane's index.
bool SolveOrcaLinearProgram2(const std::vector<OrcaHalfPlane>& planes, double max_speed, const Vec2& preferred,
                             Vec2* v, size_t* failed = nullptr);

// The paper's 3-D linear program for dense crowds where the 2-D one is
// infeasible: the velocity in D(0, max_speed) and in every hard half-plane
// that minimises the largest violation of the soft ones (variables v and that
// violation d; solved incrementally, each step a 2-D program over v on the
// plane of the constraint that became tight). dynav's hard half-planes are
// the static obstacles' (they hold 0 while the agent is clear of them, so
// they alone are always feasible then); if they are not feasible together
// with the disk, all count as soft.
Vec2 SolveOrcaLinearProgram3(const std::vector<OrcaHalfPlane>& hard, const std::vector<OrcaHalfPlane>& soft,
                             double max_speed);

// The largest violation of planes at v (0 or less: v satisfies all).
double MaxViolation(const std::vector<OrcaHalfPlane>& planes, const Vec2& v);

// A's half-planes in the order the program takes them: the static segments'
// within reach (nearest point closer than time_horizon_obst * max_speed +
// radius), then the neighbours', nearest first. neighbours are indices into
// agents.
std::vector<OrcaHalfPlane> OrcaHalfPlanes(const OrcaAgent& self, const std::vector<OrcaAgent>& agents,
                                          const std::vector<int>& neighbours, const std::vector<OrcaSegment>& segments,
                                          const OrcaParams& params, double time_step, size_t* static_count);

// The new velocity of A from its half-planes: the 2-D program, and the 3-D one
// when the 2-D is infeasible.
Vec2 OrcaVelocityFromHalfPlanes(const OrcaAgent& self, const std::vector<OrcaHalfPlane>& planes, size_t static_count);

// One ORCA step for every agent that avoids: its neighbours (within
// neighbor_dist, at most max_neighbors, found by a k-d tree over all agents'
// positions), its half-planes and the new velocity. Passive agents keep their
// velocity. Moves nothing: the caller integrates p += v * time_step.
std::vector<Vec2> OrcaVelocities(const std::vector<OrcaAgent>& agents, const std::vector<OrcaSegment>& segments,
                                 const OrcaParams& params, double time_step);

// The neighbours OrcaVelocities uses for agents[i]: indices, nearest first.
// A k-d tree built once serves every query (OrcaNeighbourIndex).
class OrcaNeighbourIndex {
 public:
  explicit OrcaNeighbourIndex(const std::vector<OrcaAgent>& agents);
  ~OrcaNeighbourIndex();
  OrcaNeighbourIndex(const OrcaNeighbourIndex&) = delete;
  OrcaNeighbourIndex& operator=(const OrcaNeighbourIndex&) = delete;
  // The agents other than agents[self] whose centres are closer than
  // neighbor_dist to it, at most max_neighbors of them, nearest first.
  void Neighbours(int self, const OrcaParams& params, std::vector<int>* out) const;

 private:
  struct Tree;
  const std::vector<OrcaAgent>& agents_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace dynav
