# Scaling (issue 7): a 100 x 100 open arena with 200 obstacles of radius
# 1.5 at speed 1; the robot crosses it corner to corner. Planner values are
# Table I's (worlds/paper/table1-sparse.yaml). bench/scale_bench.cc times it.
name: arena-100-obstacles-200
seed: 7
runs: 10
max_ticks: 300
arena: {width: 100, height: 100}
robot: {start: [1, 1], goal: [98, 98], max_speed: 1, radius: 0.5}
obstacles:
  count: 200
  radius: 1.5
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 8}     # 200 obstacles at speed 1 can reach sqrt(200) = 14.1 per tick (docs/MODEL.md, "Speed")
planners:
  A: {type: astar, safety_margin: 0.0, sensing_radius: 15.0}
  B: {type: astar-apf, safety_margin: 0.0, sensing_radius: 15.0, influence_radius: 16.0,
      repulsion_gain: 1.0, repulsion_radius: 8.0, opposite_discount: 0.35}
