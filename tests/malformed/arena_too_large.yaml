# expect: :2:16: error: arena.width: must be an integer in [1, 4096], got '5000'
arena: {width: 5000, height: 100}
