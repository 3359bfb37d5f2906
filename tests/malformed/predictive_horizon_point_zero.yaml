# expect: :3:34: error: planners.C.horizon: expected an integer, got '2.0'
planners:
  C: {type: predictive, horizon: 2.0}
