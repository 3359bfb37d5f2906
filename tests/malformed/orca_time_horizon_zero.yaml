# expect: :3:33: error: planners.R.time_horizon: must be > 0, got 0
planners:
  R: {type: orca, time_horizon: 0}
