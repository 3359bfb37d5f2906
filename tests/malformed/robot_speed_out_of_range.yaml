# expect: :2:20: error: robot.max_speed: must be an integer in [1, 10], got '11'
robot: {max_speed: 11}
