# expect: :3:20: error: planners.A.influence_radius applies to type astar-apf only, and planner A has type astar
planners:
  A: {type: astar, influence_radius: 2}
