# Table I as issue 2 first defined it, before the calibration of issue 4
# (git show eb63597:worlds/paper/table1-sparse.yaml): obstacle radius 1.5,
# safety margin 0.5, B's influence radius 8, gain 4, rho0 6, discount 0.5.
# bench/tick_bench measures the simulator on it beside the calibrated world.
name: table1-first-values
seed: 1
runs: 20
max_ticks: 2000
arena: {width: 100, height: 100}
robot: {start: [1, 1], goal: [98, 98], max_speed: 1, radius: 0.5}
obstacles:
  count: 5
  radius: 1.5
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.5, sensing_radius: 15}
  B: {type: astar-apf, safety_margin: 0.5, sensing_radius: 15, influence_radius: 8,
      repulsion_gain: 4.0, repulsion_radius: 6.0, opposite_discount: 0.5}
reference:                 # the paper's MEAN/AVERAGE row of Table I
  table: I
  A: {iterations: 81.6, distance: 106.6925, failure_rate: 0.50}
  B: {iterations: 131.35, distance: 174.6321, failure_rate: 0.05}
