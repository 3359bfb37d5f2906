# expect: :3:25: error: horizon must be a whole number of ticks
planners:
  C: {type: predictive, horizon: 2.5}
