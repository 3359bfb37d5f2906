# expect: :2:16: error: robot.start: [100, 1] lies outside the 100 x 100 arena (cells 0..99 x 0..99)
robot: {start: [100, 1], goal: [98, 98]}
