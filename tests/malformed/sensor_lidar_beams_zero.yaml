# expect: :2:38: error: robot.sensor.beams: must be an integer in [1, 4096], got '0'
robot: {sensor: {type: lidar, beams: 0}}
