# expect: :3:34: error: planners.C.horizon: expected an integer, got '2.5'
planners:
  C: {type: predictive, horizon: 2.5}
