cmake_minimum_required(VERSION 3.24)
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

# The base layer every module stands on (src/base/: InputError, AtomicFile,
# text input, number formatting); the renderer links it alone.
file(GLOB DYNAV_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/base/*.cc)
add_library(dynav_base STATIC ${DYNAV_BASE_SOURCES})
add_library(dynav::base ALIAS dynav_base)
target_include_directories(dynav_base
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(dynav_base PROPERTIES EXPORT_NAME base)
target_compile_options(dynav_base PRIVATE -Wall -Wextra)

# The simulation core: world files, physics, planning, metrics, reports.
# Each folder under src/ is one stage of the data flow (see docs/ARCHITECTURE.md).
file(GLOB_RECURSE DYNAV_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
list(FILTER DYNAV_CORE_SOURCES EXCLUDE REGEX "/src/(cli|base)/")
add_library(dynav_core_objects STATIC ${DYNAV_CORE_SOURCES} ${DYNAV_BUILD_INFO})
add_dependencies(dynav_core_objects dynav_build_info)
target_include_directories(dynav_core_objects
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(dynav_core_objects PROPERTIES EXPORT_NAME core_objects)
target_link_libraries(dynav_core_objects
  PUBLIC dynav::base Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE box2d::box2d yaml-cpp OpenSSL::Crypto nlohmann_json::nlohmann_json)
target_compile_options(dynav_core_objects PRIVATE -Wall -Wextra)
# Planner types register from static objects nothing else refers to
# (PlannerRegistrar in src/plan/*_planner.cc), so every program links the
# whole archive: a plain static link would drop them.
add_library(dynav_core INTERFACE)
add_library(dynav::core ALIAS dynav_core)
set_target_properties(dynav_core PROPERTIES EXPORT_NAME core)
target_link_libraries(dynav_core INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,dynav_core_objects>")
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

file(GLOB DYNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cc)
add_executable(dynav ${DYNAV_CLI_SOURCES})
target_include_directories(dynav PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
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
install(TARGETS dynav_base dynav_core_objects dynav_core dynav_plugin EXPORT dynavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/dynav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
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
    set_target_properties(dynav_base dynav_core_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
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
