# expect: :2:14: error: arena.map: expected a map file path, got an empty string
arena: {map: ""}
