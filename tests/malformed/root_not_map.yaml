# expect: :2:1: error: expected a map of keys, got a sequence
- name: a
- name: b
