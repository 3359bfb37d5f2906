# A planner plugin built against an installed dynav:
#   cmake -S examples/greedy_planner -B build-greedy -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-greedy
#   dynav run --plugin build-greedy/greedy.so examples/greedy_planner/greedy.yaml
cmake_minimum_required(VERSION 3.24)
project(greedy_planner LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(dynav CONFIG REQUIRED)
# dynav::plugin is headers only: the program that loads the plugin (dynav,
# or Python's dynav module) supplies dynav's code.
add_library(greedy MODULE greedy_planner.cc)
set_target_properties(greedy PROPERTIES PREFIX "")
target_link_libraries(greedy PRIVATE dynav::plugin)
