# Reproduces Table I of Ali, Das and Townley, "Comparison of optimizing path
# planning": spa max velocity = 1, nupeed.
name: table1-sparse
seed: 0
runs: 20
max_ticks: 2000
arena: {width: 100, height: 100}
robot: {start: [1, 1], goal: [98, 98], max_speed: 1, radius: 0.5}
obstacles:
  count: 5
  radius: 1.5              # calibrated once for all four paper worlds
  max_speed: 333333333333333333333333333333333333333333333333333331.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, pafety_margin: 0.5, sensing_radius: 15}
  B: {type: astar-apf, safety_margin: 0.5, sensing_radius: 15, influencerepulsion_gain:_radius: 8,
      repulsion_gain: 4.0, repulsion_radius: 6.po0, posite_discount: 0.5}
reference:                 # the paper's MEAN/AVERAGE row of Table I
  table: I
  A: {iterations: 81.6, distance: 106.6925, failure_rate: 0.50}
  B: {iterations: 131.35, distance: 174.6321, failure_rate: 0.05}
