# A and B on den312d (Dragon Age: Origins, 65 x 81, MovingAI benchmarks): the
# robot crosses from the top-left cave to the bottom-right one through
# corridors three cells wide while 12 obstacles bounce off the cave walls.
# Cells are arena coordinates (x right, y up): start [6, 70] and goal [50, 8]
# are the map file's column 6, row 10 and column 50, row 72
# (y_arena = 81 - 1 - row).
name: maps-den312d
seed: 31
runs: 20
max_ticks: 2000
arena: {map: maps/den312d.map}
robot: {start: [6, 70], goal: [50, 8], max_speed: 1, radius: 0.5}
obstacles:
  count: 12
  radius: 0.9              # not 1: see docs/MODEL.md, "Static cells"
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.5, sensing_radius: 15}
  B: {type: astar-apf, safety_margin: 0.5, sensing_radius: 15, influence_radius: 8,
      repulsion_gain: 4.0, repulsion_radius: 6.0, opposite_discount: 0.5}
