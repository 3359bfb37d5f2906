# expect: :2:7: error: runs: must be an integer in [1, 1000000], got '0'
runs: 0
