# expect: :5:3: error: duplicate key 'start' (first given at line 3, column 3)
robot:
  start: [1, 1]
  goal: [98, 98]
  start: [2, 2]
