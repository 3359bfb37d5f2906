# expect: :2:30: error: robot.sensor.fov applies to type fov or lidar only, and the sensor has type disk
robot: {sensor: {radius: 10, fov: 90}}
