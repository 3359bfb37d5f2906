find_package(GTest CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # provenance_test reads manifests
include(GoogleTest)

# One test executable per *_test.cc file; tests may reach private headers in src/.
function(dynav_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE dynav::core box2d::box2d yaml-cpp GTest::gtest_main
                        nlohmann_json::nlohmann_json ${ARGN})
  target_compile_definitions(${name} PRIVATE
    DYNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNAV_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    DYNAV_EXE="$<TARGET_FILE:dynav>")
  add_dependencies(${name} dynav)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 30)
endfunction()

file(GLOB DYNAV_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${DYNAV_CORE_TESTS})
  dynav_test(${test_source})
endforeach()

if(TARGET dynav::render)
  file(GLOB DYNAV_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cc)
  foreach(test_source ${DYNAV_RENDER_TESTS})
    dynav_test(${test_source} dynav::render)
  endforeach()
endif()

# The pinned SHA-256 of runs.csv for two paper worlds (docs/REPRODUCIBILITY.md).
add_test(NAME RunsDigests.PaperWorldsAt50Runs
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/runs_digests.sh check $<TARGET_FILE:dynav>)
