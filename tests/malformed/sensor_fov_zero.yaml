# expect: :2:34: error: robot.sensor.fov: must be in (0, 360], got 0
robot: {sensor: {type: fov, fov: 0}}
