# The Python package dynav: the extension dynav._core (pybind11) and the pure
# Python files of python/dynav/, laid out in build/python/dynav/ so that
# PYTHONPATH=build/python imports it from the build tree.
set(DYNAV_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/dynav)
# The single-file module of earlier builds, which would sit beside the package.
file(GLOB DYNAV_PYTHON_STALE ${PROJECT_BINARY_DIR}/python/dynav.cpython*.so)
if(DYNAV_PYTHON_STALE)
  file(REMOVE ${DYNAV_PYTHON_STALE})
endif()
pybind11_add_module(dynav_python module.cc args.cc records.cc py_world.cc py_simulation.cc
                    py_run.cc py_vector_sim.cc py_bench.cc vector_sim.cc env_frame.cc worker_pool.cc)
# One file per concept here, and few enough that a unity build gains nothing.
set_target_properties(dynav_python PROPERTIES OUTPUT_NAME _core UNITY_BUILD OFF
                      LIBRARY_OUTPUT_DIRECTORY ${DYNAV_PYTHON_PACKAGE})
target_link_libraries(dynav_python PRIVATE dynav::core Threads::Threads)
target_compile_options(dynav_python PRIVATE -Wall -Wextra)
# Env.render(): the OSMesa renderer, when it is built.
if(TARGET dynav_render)
  target_sources(dynav_python PRIVATE py_render.cc)
  target_compile_definitions(dynav_python PRIVATE DYNAV_PYTHON_RENDER)
  target_link_libraries(dynav_python PRIVATE dynav::render)
endif()

file(GLOB DYNAV_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dynav/*.py)
set(copied)
foreach(source ${DYNAV_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${DYNAV_PYTHON_PACKAGE}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${DYNAV_PYTHON_PACKAGE}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND copied ${DYNAV_PYTHON_PACKAGE}/${name})
endforeach()
add_custom_target(dynav_python_files ALL DEPENDS ${copied})
add_dependencies(dynav_python dynav_python_files)

# Where the target Python looks for packages under a prefix: sysconfig's
# platlib relative to its data directory (the prefix), e.g.
# lib/python3.11/dist-packages for Debian's python3, which searches
# /usr/local/lib/python3.11/dist-packages.
execute_process(
  COMMAND ${PYTHON_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
  OUTPUT_VARIABLE DYNAV_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(DYNAV_PYTHON_INSTALL_DIR ${DYNAV_PYTHON_SITE} CACHE STRING
    "Folder under the install prefix for the Python package dynav")
install(TARGETS dynav_python LIBRARY DESTINATION ${DYNAV_PYTHON_INSTALL_DIR}/dynav)
install(FILES ${DYNAV_PYTHON_SOURCES} DESTINATION ${DYNAV_PYTHON_INSTALL_DIR}/dynav)
