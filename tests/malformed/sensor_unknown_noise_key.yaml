# expect: :2:41: error: unknown key 'sigma' in robot.sensor.noise; expected one of: position, velocity
robot: {sensor: {noise: {position: 0.1, sigma: 2}}}
