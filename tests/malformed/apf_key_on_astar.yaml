# expect: :3:20: error: planners.A.repulsion_gain applies to type astar-apf only, and planner A has type astar
planners:
  A: {type: astar, repulsion_gain: 2}
