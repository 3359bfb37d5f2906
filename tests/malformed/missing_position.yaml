# expect: :4:7: error: obstacles.list[0]: missing required key 'position'
obstacles:
  list:
    - {velocity: [1, 0]}
