# CrowdNav's square crossing with 20 ORCA agents: each starts on a random
# side of a 10 x 10 square's vertical midline and heads for a random point
# on the other side; the robot crosses the square from bottom to top.
# Units and steps as circle-crossing-5.yaml.
name: crowd-square-crossing-20
seed: 1
runs: 20
max_ticks: 200
arena: {width: 21, height: 21}
robot: {start: [10, 4], goal: [10, 16], max_speed: 1, radius: 0.3}
obstacles:
  behaviour: orca
  count: 20
  radius: 0.3
  max_speed: 1.0
  spawn_clearance: 0.5
  crowd:
    scenario: square-crossing
    radius: 5              # half the square's side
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
