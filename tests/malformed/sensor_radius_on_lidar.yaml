# expect: :2:31: error: a lidar's range is robot.sensor.range, not robot.sensor.radius
robot: {sensor: {type: lidar, radius: 20}}
