# expect: :2:24: error: obstacles.max_speed: infinity is not allowed (expected a finite number >= 0)
obstacles: {max_speed: .inf}
