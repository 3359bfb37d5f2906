# Table IV's world (worlds/paper/table4-dense.yaml: same obstacles,
# same seed; obstacles at max speed 1, robot max_speed 1, 10 obstacles)
# with a unicycle (differential-drive) robot (issue 23): speed and turn
# rate held over each tick, limited with their changes; it starts facing the goal.
name: table4-unicycle
seed: 4
runs: 20
max_ticks: 2000
arena: {width: 100, height: 100}
robot: {model: unicycle, start: [1, 1], goal: [98, 98], max_speed: 1, max_accel: 0.5,
        max_omega: 1.0, max_alpha: 0.5, radius: 0.5}
obstacles:
  count: 10
  radius: 5.5
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.0, sensing_radius: 15.0}
  B: {type: astar-apf, safety_margin: 0.0, sensing_radius: 15.0, influence_radius: 16.0,
      repulsion_gain: 1.0, repulsion_radius: 8.0, opposite_discount: 0.35,
      search: local, opposite_cost: raise, opposite_of: threat, repulsion: cost, shade: scope,
      local_moves: eight}
  orca: {type: orca, safety_margin: 0.0, sensing_radius: 15.0}
  sf: {type: social-force, safety_margin: 0.0, sensing_radius: 15.0}
  dwa: {type: dwa, safety_margin: 0.0, sensing_radius: 15.0}
  # C and O search a state lattice of the model's motion primitives
  # (docs/MODEL.md, "Planners C and O").
  C: {type: predictive, safety_margin: 0.0, sensing_radius: 15.0, horizon: 20, margin: 0.5}
  O: {type: oracle, safety_margin: 0.0, sensing_radius: 15.0}
