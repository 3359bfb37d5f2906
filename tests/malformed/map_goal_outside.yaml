# expect: :3:30: error: robot.goal: [4, 3] lies outside the 4 x 4 arena
arena: {map: blocked_cell.map}
robot: {start: [0, 0], goal: [4, 3]}
