# expect: :2:27: error: robot.sensor.latency: must be an integer in [0, 1000], got '-1'
robot: {sensor: {latency: -1}}
