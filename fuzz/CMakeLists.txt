# libFuzzer targets (DYNAV_BUILD_FUZZERS, clang only); scripts/fuzz.sh builds
# and runs them. Seed corpora are in corpus/, dictionaries beside the sources.
#
# Both parsers live in src/world/ (over src/base/); the loader also finds
# planner types in the registry of src/plan/, so the fuzzers link the layers
# up to the simulation (dynav::sim, which links dynav_plan whole). The
# coverage flags are set for every target (CMakeLists.txt), those libraries
# included.
function(dynav_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE dynav::sim)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

dynav_fuzzer(world_loader_fuzzer)
dynav_fuzzer(movingai_map_fuzzer)
