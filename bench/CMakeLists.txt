find_package(benchmark CONFIG REQUIRED)

# One benchmark executable per *_bench.cc file.
function(dynav_bench source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE dynav::core box2d::box2d benchmark::benchmark ${ARGN})
  target_compile_definitions(${name} PRIVATE DYNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB DYNAV_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
if(NOT TARGET dynav::render)
  list(FILTER DYNAV_BENCHES EXCLUDE REGEX "/render_bench.cc$")
endif()
foreach(bench_source ${DYNAV_BENCHES})
  dynav_bench(${bench_source})
endforeach()

if(TARGET render_bench)
  target_link_libraries(render_bench PRIVATE dynav::render dynav_example_frames)
endif()
