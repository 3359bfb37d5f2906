# expect: :4:5: error: obstacles.list: the listed obstacles can reach 9 units per tick between them (the kinetic-energy bound sqrt(sum m v^2 / m_min)); Box2D clamps a body to 2 units per step for good, and with physics.substeps 4 the bound plus 5 % must stay within 7.619047619: raise physics.substeps to 5 or more
obstacles:
  list:
    - {position: [50, 50], velocity: [9, 0]}
