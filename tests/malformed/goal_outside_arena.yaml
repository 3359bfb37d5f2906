# expect: :2:30: error: robot.goal: [-1, 50] lies outside the 100 x 100 arena (cells 0..99 x 0..99)
robot: {start: [1, 1], goal: [-1, 50]}
