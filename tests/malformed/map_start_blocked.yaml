# expect: :3:16: error: robot.start: [1, 2] is a blocked cell
arena: {map: blocked_cell.map}
robot: {start: [1, 2], goal: [3, 3]}
