# expect: :4:20: error: obstacles.list[0]: the disk of radius 0.5 at (2.4, 1.2) overlaps the blocked cell [1, 1] of map
arena: {map: blocked_cell.map}
robot: {start: [0, 0], goal: [3, 3]}
obstacles: {list: [{position: [2.4, 1.2], radius: 0.5}]}
