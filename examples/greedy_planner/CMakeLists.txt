# An application with a planner of its own, built against an installed dynav:
#   cmake -S examples/greedy_planner -B build-greedy -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.24)  # dynav::core links its plan layer with $<LINK_LIBRARY:WHOLE_ARCHIVE>
project(greedy_planner LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(dynav CONFIG REQUIRED)
add_executable(greedy_planner greedy_planner.cc)
target_link_libraries(greedy_planner PRIVATE dynav::core)
