# Table I's world (worlds/paper/table1-sparse.yaml) for the sensing study
# (issue 25, scripts/sensor_study.sh): the planners take their sensor from
# robot.sensor instead of each fixing sensing_radius 15, so a sweep over a
# robot.sensor key reaches all of them. The default sensor is the paper's.
name: table1-sensing
seed: 1
runs: 200
max_ticks: 2000
arena: {width: 100, height: 100}
robot:
  start: [1, 1]
  goal: [98, 98]
  max_speed: 1
  radius: 0.5
  sensor: {type: disk, radius: 15}
obstacles:
  count: 5
  radius: 5.5
  max_speed: 1.0
  speed: fixed
  spawn_clearance: 3.0
physics: {substeps: 4}
planners:
  A: {type: astar, safety_margin: 0.0}
  B: {type: astar-apf, safety_margin: 0.0, influence_radius: 16.0,
      repulsion_gain: 1.0, repulsion_radius: 8.0, opposite_discount: 0.35,
      search: local, opposite_cost: raise, opposite_of: threat, repulsion: cost, shade: scope,
      local_moves: eight}
  C: {type: predictive, safety_margin: 0.0, horizon: 20, margin: 0.5}
  O: {type: oracle, safety_margin: 0.0}   # sees the true future whatever the sensor
