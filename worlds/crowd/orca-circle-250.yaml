# The ORCA paper's circle (van den Berg, Guy, Lin and Manocha, "Reciprocal
# n-body collision avoidance", 2011; RVO2's Circle example): 250 agents of
# radius 1.5 evenly spaced on a circle of radius 200, each heading for its
# antipode at preferred speed 1 (max speed 2), neighbour distance 15, at most
# 10 neighbours, time horizons 10; arrived within one radius. One unit is
# the paper's length unit, one tick a second; its time step of 0.25 s is the
# four substeps. The arena (440 x 440, the loader allows up to 4096 a side)
# holds the circle with 18.5 to spare; the robot crosses it corner to corner.
# `dynav run` prints the crowd's completion time, mean path length and
# smallest separation (docs/MODEL.md, "Crowds").
name: crowd-orca-circle-250
seed: 1
runs: 2
max_ticks: 2000
arena: {width: 440, height: 440}
robot: {start: [2, 2], goal: [437, 437], max_speed: 1, radius: 0.5}
obstacles:
  behaviour: orca
  count: 250
  radius: 1.5
  max_speed: 2.0
  crowd:
    scenario: circle-crossing
    placement: even
    radius: 200
    centre: [220, 220]
    preferred_speed: 1.0
    arrival_distance: 1.5
    on_arrival: stop
    sees_robot: false
    orca: {neighbor_dist: 15, max_neighbors: 10, time_horizon: 10, time_horizon_obst: 10}
physics: {substeps: 4}
# Every planner of the small crowd worlds, with their keys; the robot's
# sensing is the default radius. DWA needs a holonomic robot:
# orca-circle-250-holonomic.yaml.
planners:
  A: {type: astar, safety_margin: 0.0}
  B: {type: astar-apf, safety_margin: 0.0, influence_radius: 16.0, repulsion_gain: 1.0, repulsion_radius: 8.0,
      opposite_discount: 0.35}
  C: {type: predictive, safety_margin: 0.0, horizon: 20, margin: 0.5}
  O: {type: oracle, safety_margin: 0.0}
  ORCA: {type: orca, safety_margin: 0.0}
  SF: {type: social-force, safety_margin: 0.0}
  APF: {type: apf, safety_margin: 0.0}
