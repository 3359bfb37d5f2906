# expect: :3:6: error: planners.A: missing required key 'type'
planners:
  A: {safety_margin: 0.5}
