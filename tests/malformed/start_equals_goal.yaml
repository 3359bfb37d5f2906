# expect: :4:9: error: robot.goal: the goal [5, 5] equals the start
robot:
  start: [5, 5]
  goal: [5, 5]
