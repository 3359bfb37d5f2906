# expect: :3:19: error: planners.R.V0 applies to type social-force only, and planner R has type orca
planners:
  R: {type: orca, V0: 2.1}
