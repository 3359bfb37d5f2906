# expect: :3:1: error: max_ticks: expected an integer, got nothing
name: empty-value
max_ticks:
