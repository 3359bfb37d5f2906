arena: {map: maps/arena.map}
obstacles: {count: 0, speed: uniform, spawn_clearance: 0}
planners:
  A: &p {type: astar}
  B: *p
