# expect: :2:16: error: robot.start: expected [x, y] (two integers), got 3 values
robot: {start: [1, 1, 1]}
