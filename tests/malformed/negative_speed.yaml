# expect: :2:24: error: obstacles.max_speed: must be >= 0, got -0.5
obstacles: {max_speed: -0.5}
