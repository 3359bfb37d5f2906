# expect: :4:3: error: reference.C names no planner of this world (reference holds table and rows for: A, B)
reference:
  table: I
  C: {iterations: 81.6, distance: 106.7, failure_rate: 0.5}
