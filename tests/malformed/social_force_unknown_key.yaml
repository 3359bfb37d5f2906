# expect: :3:27: error: unknown key 'sigma_wall' in planners.S; expected one of: 
planners:
  S: {type: social-force, sigma_wall: 0.2}
