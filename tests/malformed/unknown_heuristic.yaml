# expect: :3:31: error: planners.A.heuristic: unknown value 'manhatan' (expected one of: euclidean, octile)
planners:
  A: {type: astar, heuristic: manhatan}
