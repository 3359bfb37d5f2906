# expect: : error: cannot place obstacle 
# Loads, but no run can place its obstacles: check must say so, as run does.
name: unplaceable
arena: {width: 100, height: 100}
obstacles:
  count: 5000
  radius: 4
