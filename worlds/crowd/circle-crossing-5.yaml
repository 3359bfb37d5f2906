# CrowdNav's standard test (Chen et al., "Crowd-robot interaction", 2019):
# five ORCA agents of radius 0.3 on a circle of radius 4 around the robot's
# way, each heading for its antipode at preferred speed 1, the robot (radius
# 0.3) crossing the circle from its bottom to its top. One unit is a metre,
# one tick a second; CrowdNav's time step of 0.25 s is the four substeps.
# The robot is invisible to the agents (sees_robot false), so every planner
# of a run meets the same crowd and O is a bound (docs/MODEL.md, "Crowds").
name: crowd-circle-crossing-5
seed: 1
runs: 20
max_ticks: 200
arena: {width: 21, height: 21}
robot: {start: [10, 6], goal: [10, 14], max_speed: 1, radius: 0.3}
obstacles:
  behaviour: orca
  count: 5
  radius: 0.3
  max_speed: 1.0
  spawn_clearance: 0.5     # CrowdNav: human and robot 0.2 apart beyond touching
  crowd:
    scenario: circle-crossing
    placement: random      # CrowdNav's: random angles, starts jittered
    radius: 4
    centre: [10.5, 10.5]
    preferred_speed: 1.0
    on_arrival: stop
    sees_robot: false
    personal_distance: 0.2
    orca: {neighbor_dist: 10, max_neighbors: 10, time_horizon: 5, time_horizon_obst: 5}
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.0}
  B: {type: astar-apf, safety_margin: 0.0, influence_radius: 16.0, repulsion_gain: 1.0, repulsion_radius: 8.0,
      opposite_discount: 0.35}
  C: {type: predictive, safety_margin: 0.0, horizon: 20, margin: 0.5}
  O: {type: oracle, safety_margin: 0.0}
  ORCA: {type: orca, safety_margin: 0.0}
  SF: {type: social-force, safety_margin: 0.0}
  APF: {type: apf, safety_margin: 0.0}
