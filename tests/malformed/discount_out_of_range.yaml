# expect: :3:43: error: planners.A.opposite_discount: must be in (0, 1], got 0
planners:
  A: {type: astar-apf, opposite_discount: 0}
