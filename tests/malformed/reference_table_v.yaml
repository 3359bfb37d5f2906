# expect: :3:10: error: reference.table: unknown value 'V' (expected one of: I, II, III, IV)
reference:
  table: V
  A: {iterations: 1, distance: 2, failure_rate: 0}
