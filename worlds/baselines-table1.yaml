# The field's baselines in the paper's Table I world (issue 24): A (the
# paper's A* replanning), ORCA (van den Berg et al. 2011) and the social
# force model (Helbing and Molnar 1995), both rounded to the grid robot's
# moves (docs/MODEL.md, "orca" and "social-force"), and the potential field
# alone (apf). Everything but the planners is table1-sparse.yaml's.
name: baselines-table1
seed: 1
runs: 20
max_ticks: 2000
arena: {width: 100, height: 100}
robot: {start: [1, 1], goal: [98, 98], max_speed: 1, radius: 0.5}
obstacles:
  count: 5
  radius: 5.5
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.0, sensing_radius: 15.0}
  ORCA: {type: orca, safety_margin: 0.0, sensing_radius: 15.0, neighbor_dist: 15.0, max_neighbors: 10,
         time_horizon: 5.0, time_horizon_obst: 0.5, preferred_speed: 1.0}
  SF: {type: social-force, safety_margin: 0.0, sensing_radius: 15.0}
  APF: {type: apf, safety_margin: 0.0, sensing_radius: 15.0}
