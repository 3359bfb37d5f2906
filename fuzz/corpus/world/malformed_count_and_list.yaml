# expect: :4:3: error: obstacles.count and obstacles.list exclude each other: give the number of random obstacles or list them, not both
obstacles:
  count: 2
  list:
    - {position: [50, 50], velocity: [1, 0]}
