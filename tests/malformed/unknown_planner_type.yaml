# expect: :3:13: error: planners.A.type: unknown value 'dijkstra' (expected one of: astar, astar-apf, oracle, predictive)
planners:
  A: {type: dijkstra}
