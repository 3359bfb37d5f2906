cmake_minimum_required(VERSION 3.24)  # $<LINK_LIBRARY:WHOLE_ARCHIVE>
project(dynav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DYNAV_BUILD_TESTS "Build the unit tests" ON)
option(DYNAV_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(DYNAV_BUILD_RENDER "Build the OSMesa renderer" ON)
option(DYNAV_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
set(DYNAV_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (see docs/ROBUSTNESS.md)")

# No fused multiply-add contraction, so that dynav's own sums round the same
# on every architecture (docs/REPRODUCIBILITY.md); on x86-64 without -march
# there is nothing to contract, so this changes no result there.
add_compile_options(-ffp-contract=off)

# A unity build (scripts/configure.sh) #includes each .cc into a batch file,
# so gcc takes a file's own Impl class holding an anonymous-namespace type for
# a header's and warns; inside one .cc that is what the namespace is for.
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()

# Set before any target so that libraries, tools, tests and fuzzers agree.
if(DYNAV_SANITIZE)
  add_compile_options(-fsanitize=${DYNAV_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${DYNAV_SANITIZE})
endif()
if(DYNAV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DYNAV_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; only the fuzzers link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(box2d CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)  # header-only; the command line only
find_package(OpenSSL REQUIRED)                 # SHA-256 of manifests (src/report/sha256.cc)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # reading manifests back (src/report/manifest.cc)
# Header-only, for the plan layer's k-d tree (src/plan/orca.cc); only
# compiling dynav needs it, so the installed package does not ask for it.
find_package(nanoflann CONFIG QUIET)
if(NOT nanoflann_FOUND)
  message(FATAL_ERROR "nanoflann (nanoflann.hpp, Debian package libnanoflann-dev) not found: "
                      "ORCA's neighbour search (src/plan/orca.cc) needs it; "
                      "bash scripts/install_deps.sh installs it")
endif()

set(DYNAV_SOURCE_COMMIT "" CACHE STRING
    "Source commit to record when building outside git (default: git describe)")
# dynav's version and source commit, regenerated at every build so that a
# manifest never names a stale commit.
set(DYNAV_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cc)
add_custom_target(dynav_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${DYNAV_BUILD_INFO} -DVERSION=${PROJECT_VERSION}
          -DDYNAV_SOURCE_COMMIT=${DYNAV_SOURCE_COMMIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${DYNAV_BUILD_INFO}
  COMMENT "Recording dynav's source commit"
  VERBATIM)

# The layers of src/, one static library each (docs/ARCHITECTURE.md,
# "Layers"): a layer links only the layers below it and includes only the
# private headers (src/LAYER/*.h) of itself and of those layers. Each library
# compiles against an include root of its own, build/layers/LAYER/, which
# holds a link to src/X for every folder X it may include and nothing else:
# #include "sim/random.h" from src/report/ is found, from src/grid/ it is
# "No such file" (tests/CMakeLists.txt builds such a file and expects the
# failure). Public headers (include/dynav/) are open to every layer.
set(DYNAV_LAYER_ROOTS ${CMAKE_CURRENT_BINARY_DIR}/layers)
function(dynav_layer_root name)  # NAME FOLDERS...: build/layers/NAME/FOLDER -> src/FOLDER
  set(root ${DYNAV_LAYER_ROOTS}/${name})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  foreach(folder ${ARGN})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder} ${root}/${folder} SYMBOLIC)
  endforeach()
endfunction()

# The plan layer is linked whole (every object file, --whole-archive) by
# everything that links it, so that an object file holding only a static
# PlannerRegistrar is kept. A static library keeps only the objects a program
# refers to; CMake refuses a library linked both whole and plain into one
# program, so every link of dynav_plan goes through this.
# By its namespaced name, which is the alias here and the imported target of
# the installed package (an export keeps the name inside the expression).
set(DYNAV_PLAN_LINK "$<LINK_LIBRARY:WHOLE_ARCHIVE,dynav::plan>")

# dynav_layer(LAYER [BELOW LAYERS...] [PRIVATE_DEPS TARGETS...] [SOURCES FILES...]):
# the static library dynav_LAYER (dynav::LAYER) of src/LAYER/*.cc, linking
# the layers BELOW it (and, through them, theirs).
function(dynav_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "BELOW;PRIVATE_DEPS;SOURCES")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cc)
  add_library(dynav_${layer} STATIC ${sources} ${arg_SOURCES})
  add_library(dynav::${layer} ALIAS dynav_${layer})
  set(visible ${layer})
  foreach(below ${arg_BELOW})
    get_target_property(below_visible dynav_${below} DYNAV_VISIBLE_LAYERS)
    list(APPEND visible ${below_visible})
    if(below STREQUAL plan)
      target_link_libraries(dynav_${layer} PUBLIC ${DYNAV_PLAN_LINK})
    else()
      target_link_libraries(dynav_${layer} PUBLIC dynav_${below})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES visible)
  dynav_layer_root(${layer} ${visible})
  set_target_properties(dynav_${layer} PROPERTIES EXPORT_NAME ${layer}
                        DYNAV_VISIBLE_LAYERS "${visible}")
  target_include_directories(dynav_${layer}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${DYNAV_LAYER_ROOTS}/${layer})
  if(arg_PRIVATE_DEPS)
    target_link_libraries(dynav_${layer} PRIVATE ${arg_PRIVATE_DEPS})
  endif()
  target_compile_options(dynav_${layer} PRIVATE -Wall -Wextra)
endfunction()

# Bottom to top; the picture in docs/ARCHITECTURE.md.
# base: InputError, AtomicFile, text input, number formatting, seeded
# randomness; the renderer links it alone.
dynav_layer(base)
target_link_libraries(dynav_base PUBLIC Eigen3::Eigen)
# world: world files (yaml-cpp) into a WorldDef, and back; the planner
# registry the planners above register into, and the plugin loader (dlopen).
dynav_layer(world BELOW base PRIVATE_DEPS yaml-cpp)
target_link_libraries(dynav_world PUBLIC ${CMAKE_DL_LIBS})
dynav_layer(physics BELOW world PRIVATE_DEPS box2d::box2d)
dynav_layer(collision BELOW world)
dynav_layer(grid BELOW world)
dynav_layer(plan BELOW collision grid world PRIVATE_DEPS $<BUILD_INTERFACE:nanoflann::nanoflann>)
dynav_layer(sim BELOW plan physics grid collision world PRIVATE_DEPS Threads::Threads)
target_link_libraries(dynav_sim PUBLIC Threads::Threads)
# report: runs.csv, summaries, manifests (with dynav's version and source
# commit), sweeps' tables, report.html.
dynav_layer(report BELOW sim SOURCES ${DYNAV_BUILD_INFO}
            PRIVATE_DEPS OpenSSL::Crypto nlohmann_json::nlohmann_json)
add_dependencies(dynav_report dynav_build_info)

# dynav::core, for embedders (docs/EMBEDDING.md): every layer of src/ but the
# command line, with dynav_plan linked whole.
add_library(dynav_core INTERFACE)
add_library(dynav::core ALIAS dynav_core)
set_target_properties(dynav_core PROPERTIES EXPORT_NAME core)
target_link_libraries(dynav_core INTERFACE dynav_report dynav_sim ${DYNAV_PLAN_LINK}
                      dynav_physics dynav_grid dynav_collision dynav_world dynav_base)
set(DYNAV_LAYERS base world physics collision grid plan sim report)
# What a planner plugin compiles against (dynav/plugin.h): the headers only,
# since the program that loads it supplies dynav's code.
add_library(dynav_plugin INTERFACE)
add_library(dynav::plugin ALIAS dynav_plugin)
set_target_properties(dynav_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(dynav_plugin INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(dynav_plugin INTERFACE Eigen3::Eigen)

if(DYNAV_BUILD_RENDER)
  add_subdirectory(render)
endif()
# Synthetic FrameSnapshots (scenes/example_frames.h) shared by the render
# tests and the render benchmark, neither of which includes the other's files.
add_library(dynav_example_frames INTERFACE)
target_include_directories(dynav_example_frames INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/scenes)

file(GLOB DYNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cc)
if(NOT TARGET dynav::render)
  # Without the renderer: `dynav render` says so (cmd_render.cc), `dynav
  # paper` draws no figures.
  list(FILTER DYNAV_CLI_SOURCES EXCLUDE REGEX "/src/cli/run_figures.cc$")
endif()
add_executable(dynav ${DYNAV_CLI_SOURCES})
dynav_layer_root(cli cli ${DYNAV_LAYERS})
target_include_directories(dynav PRIVATE ${DYNAV_LAYER_ROOTS}/cli)
target_link_libraries(dynav PRIVATE dynav::core CLI11::CLI11)
if(TARGET dynav::render)
  target_link_libraries(dynav PRIVATE dynav::render)
  target_compile_definitions(dynav PRIVATE DYNAV_HAVE_RENDER=1)
endif()
target_compile_options(dynav PRIVATE -Wall -Wextra)
# Plugins resolve dynav's functions against the program (dynav/plugin.h).
set_target_properties(dynav PROPERTIES ENABLE_EXPORTS ON)
# dynav sweep's plotting script: the source tree's, else the installed copy.
target_compile_definitions(dynav PRIVATE
  DYNAV_SOURCE_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/sweep_plots.py")

# cmake --install: the public headers, the core library and a CMake package,
# so that an application says find_package(dynav CONFIG) and links dynav::core
# (docs/EMBEDDING.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(DYNAV_INSTALLED_LIBRARIES)
foreach(layer ${DYNAV_LAYERS})
  list(APPEND DYNAV_INSTALLED_LIBRARIES dynav_${layer})
endforeach()
if(TARGET dynav_render)
  list(APPEND DYNAV_INSTALLED_LIBRARIES dynav_render)
  set(DYNAV_PACKAGE_HAS_RENDER ON)   # read by cmake/dynavConfig.cmake.in
  set(DYNAV_RENDER_HEADER_EXCLUDE)
else()
  set(DYNAV_PACKAGE_HAS_RENDER OFF)
  set(DYNAV_RENDER_HEADER_EXCLUDE PATTERN render.h EXCLUDE)
endif()
install(TARGETS ${DYNAV_INSTALLED_LIBRARIES} dynav_core dynav_plugin EXPORT dynavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/dynav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        ${DYNAV_RENDER_HEADER_EXCLUDE})
install(TARGETS dynav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/sweep_plots.py DESTINATION ${CMAKE_INSTALL_DATADIR}/dynav)
# The worlds, so that an installed `dynav paper` finds its four worlds (and
# paper_runs.csv) in PREFIX/share/dynav/worlds/paper from any folder.
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dynav/worlds)
set(DYNAV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dynav)
install(EXPORT dynavTargets NAMESPACE dynav:: DESTINATION ${DYNAV_CMAKE_DIR})
configure_package_config_file(cmake/dynavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/dynavConfig.cmake INSTALL_DESTINATION ${DYNAV_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dynavConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dynavConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dynavConfigVersion.cmake
        DESTINATION ${DYNAV_CMAKE_DIR})

# The Python module (pybind11), built into build/python; not under sanitizers,
# which a plain python3 cannot load.
if(DYNAV_SANITIZE)
  set(DYNAV_PYTHON_DEFAULT OFF)
else()
  set(DYNAV_PYTHON_DEFAULT ON)
endif()
option(DYNAV_BUILD_PYTHON "Build the Python module dynav (pybind11)" ${DYNAV_PYTHON_DEFAULT})
if(DYNAV_BUILD_PYTHON)
  # Debian's python3, which has python3-numpy and python3-pytest, over any
  # other python3 on PATH.
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 CONFIG)
  if(pybind11_FOUND)
    # The module is a shared object that holds the static core.
    foreach(layer ${DYNAV_LAYERS})
      set_target_properties(dynav_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endforeach()
    if(TARGET dynav_render)  # Env.render() draws with it
      set_target_properties(dynav_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
    add_subdirectory(python)
  endif()
endif()

if(DYNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DYNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DYNAV_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
