# expect: :2:21: error: physics.substeps: must be an integer in [1, 64], got '65'
physics: {substeps: 65}
