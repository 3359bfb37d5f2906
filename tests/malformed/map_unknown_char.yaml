# expect-in: unknown_char.map:6:3: error: unknown map character 'x'
arena: {map: unknown_char.map}
robot: {start: [0, 0], goal: [3, 3]}
