# expect: :4:7: error: obstacles.list[0]: the disk of radius 1 at (99.5, 50) does not lie inside the 100 x 100 arena
obstacles:
  list:
    - {position: [99.5, 50], velocity: [1, 0], radius: 1}
