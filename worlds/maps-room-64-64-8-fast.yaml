# maps-room-64-64-8 with a robot three times as fast (max_speed 3): its
# moves of up to 3 cells per axis must thread the one-cell doors with the
# whole disk (docs/MODEL.md, "The robot's walls"); README's map figure.
# A and B on room-64-64-8 (64 x 64, MovingAI benchmarks): 64 rooms of 7 x 7
# cells joined by doors one cell wide. The 15 obstacles (diameter 1.8) cannot
# pass a door, so each stays in its room; the robot must cross rooms that hold
# one. Cells are arena coordinates (x right, y up): start [4, 59] and goal
# [60, 4] are the map file's column 4, row 4 and column 60, row 59
# (y_arena = 64 - 1 - row).
name: maps-room-64-64-8-fast
seed: 8
runs: 20
max_ticks: 2000
arena: {map: maps/room-64-64-8.map}
robot: {start: [4, 59], goal: [60, 4], max_speed: 3, radius: 0.5}
obstacles:
  count: 15
  radius: 0.9              # not 1: see docs/MODEL.md, "Static cells"
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.5, sensing_radius: 15}
  B: {type: astar-apf, safety_margin: 0.5, sensing_radius: 15, influence_radius: 8,
      repulsion_gain: 4.0, repulsion_radius: 6.0, opposite_discount: 0.5}
