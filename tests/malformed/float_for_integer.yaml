# expect: :3:14: error: robot.max_speed: expected an integer, got '1.5'
robot:
  max_speed: 1.5
