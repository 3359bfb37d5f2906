# expect-in: bad_header.map:3:1: error: expected 'width W', got 'widht 4'
arena: {map: bad_header.map}
robot: {start: [0, 0], goal: [3, 3]}
