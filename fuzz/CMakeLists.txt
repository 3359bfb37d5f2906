# libFuzzer targets (DYNAV_BUILD_FUZZERS, clang only); scripts/fuzz.sh builds
# and runs them. Seed corpora are in corpus/, dictionaries beside the sources.
#
# Both parsers live in src/world/ (over src/base/); the loader also finds planner types in the
# registry (src/plan/create_planner.cc), which builds the planners, so src/plan/
# and the swept tests it uses come along, and with the oracle (which simulates
# a run's obstacles) the simulation, grid and physics. Of the reports only the
# run record comes along (the simulation names outcomes; a unity build links
# every file of a batch, so nothing the batch names may be missing).
file(GLOB DYNAV_WORLD_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/base/*.cc ${PROJECT_SOURCE_DIR}/src/world/*.cc
     ${PROJECT_SOURCE_DIR}/src/plan/*.cc ${PROJECT_SOURCE_DIR}/src/collision/*.cc
     ${PROJECT_SOURCE_DIR}/src/sim/*.cc ${PROJECT_SOURCE_DIR}/src/grid/*.cc ${PROJECT_SOURCE_DIR}/src/physics/*.cc
     ${PROJECT_SOURCE_DIR}/src/report/run_record.cc)
add_library(dynav_fuzz_world STATIC ${DYNAV_WORLD_SOURCES})
target_include_directories(dynav_fuzz_world
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dynav_fuzz_world PUBLIC Eigen3::Eigen Threads::Threads PRIVATE yaml-cpp box2d::box2d)

function(dynav_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE dynav_fuzz_world)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

dynav_fuzzer(world_loader_fuzzer)
dynav_fuzzer(movingai_map_fuzzer)
