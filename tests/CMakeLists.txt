find_package(GTest CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # provenance_test reads manifests
include(GoogleTest)

# All *_test.cc files of a folder go into one test executable: linking the
# static core and Box2D once instead of once per file is most of what a
# build of the suite costs (three builds in scripts/test.sh). ctest still
# runs every TEST as a process of its own. Tests may reach private headers
# in src/.
function(dynav_test_executable name sources)
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE dynav::core box2d::box2d yaml-cpp GTest::gtest_main
                        nlohmann_json::nlohmann_json ${ARGN})
  target_compile_definitions(${name} PRIVATE
    DYNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNAV_EXE="$<TARGET_FILE:dynav>")
  if(TARGET dynav::render)  # tests of figures skip without the renderer
    target_compile_definitions(${name} PRIVATE DYNAV_HAVE_RENDER=1)
  endif()
  add_dependencies(${name} dynav)
  # Under the sanitizers the test code itself is not instrumented (it links
  # the runtime, and the library it calls is): instrumenting the test
  # batches made them compile 3.5 times slower (user time of one batch, 97 s
  # against 27 s; docs/PERFORMANCE.md), the largest part of the sanitized
  # build, while the checks that matter are those in the code under test.
  if(DYNAV_SANITIZE)
    target_compile_options(${name} PRIVATE -fno-sanitize=all)
  endif()
  set_target_properties(${name} PROPERTIES ENABLE_EXPORTS ON)  # plugin_test loads plugins
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB DYNAV_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
dynav_test_executable(dynav_tests "${DYNAV_CORE_TESTS}")

# Plugins for plugin_test.cc and the Python tests: the example planner, and
# libraries that must be refused (tests/plugins/).
function(dynav_test_plugin name source)
  add_library(${name} MODULE ${source})
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
  target_link_libraries(${name} PRIVATE dynav::plugin)
  add_dependencies(dynav_tests ${name})
endfunction()
dynav_test_plugin(greedy ${PROJECT_SOURCE_DIR}/examples/greedy_planner/greedy_planner.cc)
dynav_test_plugin(not_a_plugin ${CMAKE_CURRENT_SOURCE_DIR}/plugins/not_a_plugin.cc)
dynav_test_plugin(other_abi_plugin ${CMAKE_CURRENT_SOURCE_DIR}/plugins/other_abi_plugin.cc)
dynav_test_plugin(empty_plugin ${CMAKE_CURRENT_SOURCE_DIR}/plugins/empty_plugin.cc)
dynav_test_plugin(cheating_plugin ${CMAKE_CURRENT_SOURCE_DIR}/plugins/cheating_plugin.cc)
target_compile_definitions(dynav_tests PRIVATE DYNAV_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins")

if(TARGET dynav::render)
  file(GLOB DYNAV_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cc)
  dynav_test_executable(dynav_render_tests "${DYNAV_RENDER_TESTS}" dynav::render dynav_example_frames)
endif()

# The layers' include roots (CMakeLists.txt, dynav_layer): a lower layer
# cannot include a higher one's private headers. The same file compiles
# against sim's root and fails, header not found, against grid's.
foreach(layer_check IN ITEMS "UpwardIncludeIsNotFound;grid" "IncludeFromTheLayerItselfIsFound;sim")
  list(GET layer_check 0 check_name)
  list(GET layer_check 1 check_layer)
  add_test(NAME Layers.${check_name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${DYNAV_LAYER_ROOTS}/${check_layer}
                   ${CMAKE_CURRENT_SOURCE_DIR}/layers/upward_include.cc)
endforeach()
set_tests_properties(Layers.UpwardIncludeIsNotFound PROPERTIES
                     PASS_REGULAR_EXPRESSION "sim/energy_guard.h.*(No such file|not found)")

# Built without the renderer (-DDYNAV_BUILD_RENDER=OFF): what dynav render
# and dynav paper do then.
if(NOT TARGET dynav::render)
  add_test(NAME NoRender.RenderRefusesAndPaperWritesNoFigures
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_render_test.sh $<TARGET_FILE:dynav>)
endif()

# The pinned SHA-256 of runs.csv for two paper worlds (docs/REPRODUCIBILITY.md).
add_test(NAME RunsDigests.PaperWorldsAt50Runs
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/runs_digests.sh check $<TARGET_FILE:dynav>)


# The sweep's crash-rate plot keeps equal lines apart (scripts/sweep_plots.py),
# where Debian's python3 has matplotlib (python3-matplotlib).
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib"
                RESULT_VARIABLE DYNAV_NO_MATPLOTLIB OUTPUT_QUIET ERROR_QUIET)
if(DYNAV_NO_MATPLOTLIB EQUAL 0)
  add_test(NAME SweepPlots.EqualLinesStayApart
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/sweep_plots_test.py)
endif()

# Whole-process tests of the installed tree and of kill -9: the Release
# suite runs them; under the sanitizers they would repeat it at several
# times the cost (scripts/test.sh's budget), since they test files and
# processes, not memory.
if(NOT DYNAV_SANITIZE)
  # The installed dynav from an empty folder: `dynav paper --runs 2` finds
  # the installed paper worlds (tests/install_paper_test.sh).
  add_test(NAME Install.PaperRunsFromThePrefixInAnEmptyFolder
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_paper_test.sh ${PROJECT_BINARY_DIR}
                   $<IF:$<TARGET_EXISTS:dynav_render>,figures,no-figures>)
  # kill -9 at random moments of a run or a sweep, then --resume: the folder
  # byte-identical (issue 26). The full 50-trial probe is
  # scripts/kill_resume_trials.sh's default; CI runs a sample.
  add_test(NAME KillResume.ThreeTrials
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/kill_resume_trials.sh $<TARGET_FILE:dynav> 3 40)
  add_test(NAME KillResume.SweepThreeTrials
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/kill_resume_trials.sh $<TARGET_FILE:dynav> 3 10 sweep)
endif()
