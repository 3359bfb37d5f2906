# expect: :3:34: error: planners.C.horizon: expected an integer, got '1e1'
planners:
  C: {type: predictive, horizon: 1e1}
