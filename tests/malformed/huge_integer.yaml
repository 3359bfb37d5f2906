# expect: :2:12: error: max_ticks: must be an integer in [1, 1000000], got '99999999999999999999999999'
max_ticks: 99999999999999999999999999
