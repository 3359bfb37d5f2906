# expect: :4:56: error: reference.A.failure_rate: must be in [0, 1], got 1.5
reference:
  table: I
  A: {iterations: 81.6, distance: 106.7, failure_rate: 1.5}
