# expect: :2:1: error: robot.start and robot.goal default to [1, 1] and [98, 98], which do not fit the 50 x 50 arena; give both
arena: {width: 50, height: 50}
