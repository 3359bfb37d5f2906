# expect: :2:1: error: YAML syntax: unexpected ','
,
