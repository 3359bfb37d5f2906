# expect: :5:3: error: unknown key 'raduis' in obstacles; did you mean 'radius'?
name: unknown-key
obstacles:
  count: 5
  raduis: 1.5
