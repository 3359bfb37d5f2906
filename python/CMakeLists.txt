# env.py is Python source the module runs at import: dynav.Env.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/env.py DYNAV_ENV_PY)
configure_file(env_py.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/env_py.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS env.py)
pybind11_add_module(dynav_python dynav_module.cc)
target_include_directories(dynav_python PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(dynav_python PROPERTIES OUTPUT_NAME dynav
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(dynav_python PRIVATE dynav::core)
target_compile_options(dynav_python PRIVATE -Wall -Wextra)
install(TARGETS dynav_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
