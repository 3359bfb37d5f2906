# expect: :2:24: error: robot.sensor.type: unknown value 'sonar' (expected one of: disk, fov, lidar)
robot: {sensor: {type: sonar}}
