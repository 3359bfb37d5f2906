# expect: :4:7: error: obstacles.list[0]: speed 9 exceeds 8 units per tick: Box2D moves a body at most 2 units per step and physics.substeps is 4; raise physics.substeps
obstacles:
  list:
    - {position: [50, 50], velocity: [9, 0]}
