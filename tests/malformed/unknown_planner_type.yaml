# expect: :3:13: error: planners.A.type: unknown value 'dijkstra' (expected one of: 
planners:
  A: {type: dijkstra}
