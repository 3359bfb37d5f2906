# expect: :2:7: error: seed: must be an integer in [0, 9223372036854775807], got '-1'
seed: -1
