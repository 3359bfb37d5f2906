# expect: :2:29: error: robot.sensor.beams applies to type lidar only, and the sensor has type fov
robot: {sensor: {type: fov, beams: 90}}
