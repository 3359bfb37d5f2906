# expect: :3:11: error: obstacles.radius: NaN is not allowed (expected a finite number > 0)
obstacles:
  radius: .nan
