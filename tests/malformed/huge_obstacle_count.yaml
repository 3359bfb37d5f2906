# expect: :2:20: error: obstacles.count: must be an integer in [0, 100000], got '1000000'
obstacles: {count: 1000000}
