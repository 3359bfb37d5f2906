# expect: :2:14: error: arena.map: cannot read map file
arena: {map: .}
