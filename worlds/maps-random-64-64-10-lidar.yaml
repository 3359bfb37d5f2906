# maps-random-64-64-10 seen through a lidar (docs/MODEL.md, "Sensing"): 360
# beams over 270 degrees along the last move, 20 units of range, cast
# against the obstacles, the map's cells and the border; the planners get
# the disks estimated from the returns, not the truth. The frames of
# `dynav render --frames` draw the field of view, the beams and the
# estimates beside the true disks.
name: maps-random-64-64-10-lidar
seed: 10
runs: 20
max_ticks: 2000
arena: {map: maps/random-64-64-10.map}
robot:
  start: [1, 1]
  goal: [62, 62]
  max_speed: 1
  radius: 0.5
  sensor: {type: lidar, beams: 360, fov: 270, range: 20}
obstacles:
  count: 10
  radius: 0.9
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.5}
  B: {type: astar-apf, safety_margin: 0.5, influence_radius: 8,
      repulsion_gain: 4.0, repulsion_radius: 6.0, opposite_discount: 0.5}
  C: {type: predictive, safety_margin: 0.5}
