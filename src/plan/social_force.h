// The social force model of D. Helbing and P. Molnar, "Social force model
// for pedestrian dynamics", Physical Review E 51, 4282 (1995), with its
// parameter names. Pure geometry over disks and wall segments, no planner
// types, so that a crowd of agents can use it as well as the robot.
//
// Units: any length and time unit, used consistently (dynav's planner: cells
// and ticks). A force here is an acceleration, length per time unit squared.
//
// F_a = (v0 e_a - v_a) / tau                              driving term
//     + sum_b w(e_a, -f_ab) f_ab,  f_ab = -grad_r V(b(r)) agents
//     + sum_B -grad_r U(|r_aB|)                           walls
// with r = r_a - r_b, y = r - v_b delta_t (b's velocity times delta_t),
// 2 b = sqrt((|r| + |y|)^2 - (|v_b| delta_t)^2), the semi-minor axis of the
// ellipse through a with foci at b and at b's position delta_t ahead;
// V(b) = V0 exp(-(b - (r_a + r_b)) / sigma), U(d) = U0 exp(-(d - r_a) / R),
// and w(e, f) = 1 when e . f >= |f| cos(phi), else c (the angle of sight
// 2 phi). The paper's pedestrians are points; dynav's are disks, so both
// potentials are measured from the surfaces (radii 0: the paper's form).
#pragma once

#include <vector>

#include "dynav/geometry.h"
#include "plan/line_segment.h"

namespace dynav {

struct SocialForceParams {
  double v0 = 1.0;       // v_a^0: the desired speed
  double tau = 1.0;      // tau_a: the relaxation time
  double V0 = 2.1;       // V_ab^0: the agents' potential at contact
  double sigma = 0.3;    // sigma: its range
  double delta_t = 2.0;  // Delta t: how far ahead the ellipse looks along b's velocity
  double U0 = 10.0;      // U_aB^0: the walls' potential at contact
  double R = 0.2;        // R: its range
  double phi = 100.0;    // phi, degrees: half the angle of sight
  double c = 0.5;        // the weight of what lies outside it
};

struct SocialAgent {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double radius = 0.0;
};

// (v0 e - v) / tau; e the unit direction to the goal (zero at the goal).
Vec2 SocialDrivingForce(const Vec2& velocity, const Vec2& e, const SocialForceParams& p);
// f_ab, b's repulsion of a before the sight weight.
Vec2 SocialAgentRepulsion(const SocialAgent& a, const SocialAgent& b, const SocialForceParams& p);
// w(e, f): 1 inside the angle of sight around e, else c.
double SocialSightWeight(const Vec2& e, const Vec2& f, const SocialForceParams& p);
// -grad U from the wall's point nearest a (none when a's centre is on it).
Vec2 SocialWallRepulsion(const SocialAgent& a, const LineSegment& wall, const SocialForceParams& p);
// The whole of F_a.
Vec2 SocialForce(const SocialAgent& a, const Vec2& e, const std::vector<SocialAgent>& others,
                 const std::vector<LineSegment>& walls, const SocialForceParams& p);

}  // namespace dynav
