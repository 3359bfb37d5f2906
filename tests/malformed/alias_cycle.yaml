# expect: :4:7: error: nested more than 64 levels deep (an alias inside its own anchor?)
# yaml-cpp registers the anchor before the map it names, so the alias inside
# makes the map contain itself (found by world_loader_fuzzer).
name: &loop {inner: *loop}
