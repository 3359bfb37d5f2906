# expect: :2:17: error: robot.radius: number is out of the range of a double, got '1e999'
robot: {radius: 1e999}
