# expect: :3:11: error: obstacles.radius: a disk of radius 51 does not fit in the 100 x 100 arena
obstacles:
  radius: 51
