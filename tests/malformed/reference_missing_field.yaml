# expect: :4:6: error: reference.A: missing required key 'distance'
reference:
  table: I
  A: {iterations: 81.6, failure_rate: 0.5}
