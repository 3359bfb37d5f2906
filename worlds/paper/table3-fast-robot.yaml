# Reproduces Table III of Ali, Das and Townley, "Comparison of optimizing path
# planning": slower than MR sparsely populated dynamic obstacles
# (obstacle max velocity = 1.0, MR max velocity = 2, number of obstacles = 5).
# The four paper worlds share every calibrated value; they differ only in the
# obstacle count, the obstacle speed and the robot speed.
name: table3-fast-robot
seed: 3
runs: 20
max_ticks: 2000
arena: {width: 100, height: 100}
robot: {start: [1, 1], goal: [98, 98], max_speed: 2, radius: 0.5}
obstacles:
  count: 5
  radius: 5.5              # calibrated once for all four paper worlds (docs/CALIBRATION.md)
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.0, sensing_radius: 15.0}
  B: {type: astar-apf, safety_margin: 0.0, sensing_radius: 15.0, influence_radius: 16.0,
      repulsion_gain: 1.0, repulsion_radius: 8.0, opposite_discount: 0.35,
      search: local, opposite_cost: raise, opposite_of: threat, repulsion: cost, shade: scope,
      local_moves: eight}
  # Beyond the paper (issue 15): C predicts and plans in space-time; O is the
  # oracle bound (docs/MODEL.md, "Planners C and O"; horizon and margin: docs/CALIBRATION.md).
  C: {type: predictive, safety_margin: 0.0, sensing_radius: 15.0, horizon: 20, margin: 0.5}
  O: {type: oracle, safety_margin: 0.0, sensing_radius: 15.0}
reference:                 # the paper's MEAN/AVERAGE row of Table III
  table: III
  A: {iterations: 41.35, distance: 110.3418, failure_rate: 0.35}
  B: {iterations: 82.65, distance: 210.1788, failure_rate: 0.0}
