# expect: :4:3: error: arena.width cannot be given with arena.map: the map sets the arena's size
arena:
  map: tiny.map
  width: 100
