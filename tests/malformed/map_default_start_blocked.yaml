# expect: :2:1: error: robot.start is not given and its default
arena: {map: blocked_cell.map}
robot: {goal: [3, 3]}
