# orca-circle-250.yaml with a holonomic robot, for DWA and for A, B, ORCA and
# SF commanding a continuous velocity (as circle-crossing-5-holonomic.yaml is
# to circle-crossing-5.yaml); C, O and APF plan integer moves and run on the
# grid robot of orca-circle-250.yaml. max_accel 2 lets the robot take any
# velocity of norm at most max_speed each tick. The crowd is that world's,
# run for run (same seed, same agents).
name: crowd-orca-circle-250-holonomic
seed: 1
runs: 2
max_ticks: 2000
arena: {width: 440, height: 440}
robot: {model: holonomic, start: [2, 2], goal: [437, 437], max_speed: 1, max_accel: 2, radius: 0.5}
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
planners:
  A: {type: astar, safety_margin: 0.0}
  B: {type: astar-apf, safety_margin: 0.0, influence_radius: 16.0, repulsion_gain: 1.0, repulsion_radius: 8.0,
      opposite_discount: 0.35}
  ORCA: {type: orca, safety_margin: 0.0}
  SF: {type: social-force, safety_margin: 0.0}
  DWA: {type: dwa, safety_margin: 0.0}
