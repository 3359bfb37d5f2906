# expect: :4:3: error: obstacles.max_speed applies to random obstacles (count) only
obstacles:
  list: [{position: [50, 50]}]
  max_speed: 2
