# expect: :3:3: error: planner name 'A/B' is not a safe name (use letters, digits, '.', '_' and '-', not starting with '.')
planners:
  A/B: {type: astar}
