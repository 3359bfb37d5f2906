# expect: :2:27: error: robot.sensor.dropout: must be in [0, 1], got 1.5
robot: {sensor: {dropout: 1.5}}
