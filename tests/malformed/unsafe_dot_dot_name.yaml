# expect: :2:7: error: name: '..' is not a safe name (use letters, digits, '.', '_' and '-', not starting with '.')
name: ..
