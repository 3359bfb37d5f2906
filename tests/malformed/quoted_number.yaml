# expect: :2:7: error: runs: expected an integer, got the quoted string '20'
runs: "20"
