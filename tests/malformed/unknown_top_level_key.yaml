# expect: :3:1: error: unknown key 'sed' at the top level; did you mean 'seed'?
name: typo
sed: 3
