# square-crossing-20.yaml with a holonomic robot, for the planners that need one (dwa)
# or command one directly (orca, social-force), and A and B through the
# path tracker (docs/MODEL.md, "Continuous robots"). max_accel 2 lets the
# robot take any velocity of norm at most max_speed each tick, as CrowdNav's
# holonomic robot does. C, O and apf plan integer moves, and a diagonal one
# is sqrt(2) above max_speed 1: they run on the grid robot of square-crossing-20.yaml.
# The crowd is that world's, run for run (same seed, same agents).
name: crowd-square-crossing-20-holonomic
seed: 1
runs: 20
max_ticks: 200
arena: {width: 21, height: 21}
robot: {model: holonomic, start: [10, 4], goal: [10, 16], max_speed: 1, max_accel: 2, radius: 0.3}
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
  ORCA: {type: orca, safety_margin: 0.0}
  SF: {type: social-force, safety_margin: 0.0}
  DWA: {type: dwa, safety_margin: 0.0}
