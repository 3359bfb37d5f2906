# A and B on random-64-64-10 (64 x 64, MovingAI benchmarks): 10 % of the cells
# blocked at random, so the 10 obstacles keep bouncing off the corners of
# single cells and small clumps. Cells are arena coordinates (x right, y up):
# start [1, 1] and goal [62, 62] are the map file's column 1, row 62 and
# column 62, row 1 (y_arena = 64 - 1 - row).
name: maps-random-64-64-10
seed: 10
runs: 20
max_ticks: 2000
arena: {map: maps/random-64-64-10.map}
robot: {start: [1, 1], goal: [62, 62], max_speed: 1, radius: 0.5}
obstacles:
  count: 10
  radius: 0.9              # not 1: see docs/MODEL.md, "Static cells"
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.5, sensing_radius: 15}
  B: {type: astar-apf, safety_margin: 0.5, sensing_radius: 15, influence_radius: 8,
      repulsion_gain: 4.0, repulsion_radius: 6.0, opposite_discount: 0.5}
