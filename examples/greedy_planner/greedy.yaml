# The paper's Table I world with the greedy plugin beside A and B:
#   dynav run --plugin build-greedy/greedy.so examples/greedy_planner/greedy.yaml
name: greedy-table1
seed: 1
runs: 20
arena: {width: 100, height: 100}
robot: {start: [1, 1], goal: [98, 98], max_speed: 1, radius: 0.5}
obstacles: {count: 5, radius: 5.5, max_speed: 1.0, speed: fixed}
physics: {substeps: 4}
planners:
  A: {type: astar, sensing_radius: 15}
  B: {type: astar-apf, sensing_radius: 15, influence_radius: 16}
  G: {type: greedy, patience: 2, sensing_radius: 15}
