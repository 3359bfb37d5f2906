# expect: : error: cannot place obstacle 
# Loads, but no run can place its obstacles: check must say so, as run does.
# (Slow obstacles, so that the speed rule of docs/MODEL.md lets it through.)
name: unplaceable
arena: {width: 100, height: 100}
obstacles:
  count: 5000
  radius: 4
  max_speed: 0.1
