# libFuzzer targets (DYNAV_BUILD_FUZZERS, clang only); scripts/fuzz.sh builds
# and runs them. Seed corpora are in corpus/, dictionaries beside the sources.
function(dynav_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE dynav::core)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

dynav_fuzzer(world_loader_fuzzer)
dynav_fuzzer(movingai_map_fuzzer)
