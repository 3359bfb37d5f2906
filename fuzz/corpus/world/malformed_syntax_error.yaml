# expect: :3:1: error: YAML syntax: end of map flow not found
robot: {start: [1, 1], goal: [98, 98]
runs: 20
