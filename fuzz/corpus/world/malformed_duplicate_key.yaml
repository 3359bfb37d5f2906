# expect: :5:1: error: duplicate key 'seed' (first given at line 3, column 1)
name: dup
seed: 1
runs: 20
seed: 2
