# expect: :3:24: error: obstacles.max_speed: 5 obstacles at speed 3.9e+53 can reach 8.720665112e+53 units per tick between them (the kinetic-energy bound sqrt(sum m v^2 / m_min)); Box2D clamps a body to 2 units per step for good, and with physics.substeps 4 the bound plus 5 % must stay within 7.619047619: lower the speeds or the count: even physics.substeps 64, the most allowed, keeps only 121.9047619 units per tick
physics: {substeps: 4}
obstacles: {max_speed: 3.9e53}
