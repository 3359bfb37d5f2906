pybind11_add_module(dynav_python dynav_module.cc)
set_target_properties(dynav_python PROPERTIES OUTPUT_NAME dynav
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(dynav_python PRIVATE dynav::core)
target_compile_options(dynav_python PRIVATE -Wall -Wextra)
install(TARGETS dynav_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
