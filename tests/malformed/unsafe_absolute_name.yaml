# expect: :2:7: error: name: '/tmp/x' is not a safe name (use letters, digits, '.', '_' and '-', not starting with '.')
name: /tmp/x
