# expect-in: short_row.map:6:4: error: map row is too short: 3 characters, expected 4
arena: {map: short_row.map}
robot: {start: [0, 0], goal: [3, 3]}
