# expect: :5:7: error: obstacles.list[1]: overlaps obstacles.list[0]
obstacles:
  list:
    - {position: [50, 50], velocity: [1, 0]}
    - {position: [52, 50], velocity: [0, 1]}
