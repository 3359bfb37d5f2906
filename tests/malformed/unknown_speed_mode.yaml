# expect: :2:20: error: obstacles.speed: unknown value 'random' (expected one of: fixed, uniform)
obstacles: {speed: random}
