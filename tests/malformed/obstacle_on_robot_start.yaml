# expect: :4:7: error: obstacles.list[0]: overlaps the robot at its start [1, 1]
obstacles:
  list:
    - {position: [1.5, 1.5], radius: 1}
