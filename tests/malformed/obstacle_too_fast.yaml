# expect: :3:24: error: obstacles.max_speed: speed 2.5 exceeds 2 units per tick: Box2D moves a body at most 2 units per step and physics.substeps is 1; raise physics.substeps
physics: {substeps: 1}
obstacles: {max_speed: 2.5}
