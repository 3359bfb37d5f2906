# expect: :3:24: error: obstacles.max_speed: 5 obstacles at speed 1 can reach 2.236067977 units per tick between them (the kinetic-energy bound sqrt(sum m v^2 / m_min)); Box2D clamps a body to 2 units per step for good, and with physics.substeps 1 the bound plus 5 % must stay within 1.904761905: raise physics.substeps to 2 or more
physics: {substeps: 1}
obstacles: {max_speed: 1}
