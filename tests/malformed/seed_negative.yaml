# expect: :2:7: error: seed: expected an integer in [0, 18446744073709551615], got '-1'
seed: -1
