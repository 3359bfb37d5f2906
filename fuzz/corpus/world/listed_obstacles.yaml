name: listed
seed: 7
runs: 3
max_ticks: 100
arena: {width: 20, height: 10}
robot: {start: [0, 0], goal: [19, 9], max_speed: 2, radius: 0.4, goal_tolerance: 0}
obstacles:
  radius: 1
  list:
    - {position: [5, 5], velocity: [0.5, -0.5]}
    - {position: [10, 5], radius: 2}
physics: {substeps: 2}
planners:
  fast: {type: astar, heuristic: octile}
  apf: {type: astar-apf, repulsion_gain: 0, opposite_discount: 1}
reference:
  table: II
  fast: {iterations: 1, distance: 2, failure_rate: 0, runs: 3}
