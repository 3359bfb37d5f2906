# Scaling (issue 7): a 500 x 500 open arena with 1000 obstacles of radius
# 1.5 at speed 1; the robot crosses it corner to corner. Planner values are
# Table I's (worlds/paper/table1-sparse.yaml). bench/scale_bench.cc times it.
name: arena-500-obstacles-1000
seed: 7
runs: 10
max_ticks: 1500
arena: {width: 500, height: 500}
robot: {start: [1, 1], goal: [498, 498], max_speed: 1, radius: 0.5}
obstacles:
  count: 1000
  radius: 1.5
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 17}    # 1000 obstacles at speed 1 can reach sqrt(1000) = 31.6 per tick (docs/MODEL.md, "Speed")
planners:
  A: {type: astar, safety_margin: 0.0, sensing_radius: 15.0}
  B: {type: astar-apf, safety_margin: 0.0, sensing_radius: 15.0, influence_radius: 16.0,
      repulsion_gain: 1.0, repulsion_radius: 8.0, opposite_discount: 0.35}
