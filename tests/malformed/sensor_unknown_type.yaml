# expect: :2:24: error: robot.sensor.type: unknown value 'lidar' (expected one of: disk, fov)
robot: {sensor: {type: lidar}}
