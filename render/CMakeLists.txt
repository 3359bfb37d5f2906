# Off-screen rendering of FrameSnapshots (OSMesa, libpng, giflib, FreeType).
# GL, png, gif and FreeType types stay inside this folder; include/dynav/render.h
# is the whole public surface.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(GIF 5 REQUIRED)
find_package(Freetype REQUIRED)

file(GLOB DYNAV_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(dynav_render STATIC ${DYNAV_RENDER_SOURCES})
add_library(dynav::render ALIAS dynav_render)
set_target_properties(dynav_render PROPERTIES EXPORT_NAME render)  # installed as dynav::render
target_include_directories(dynav_render
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# libOSMesa (which exports the gl* entry points itself) is loaded at run time
# by gl_library.cc, so only its headers are needed here.
target_include_directories(dynav_render PRIVATE ${OSMESA_INCLUDE_DIRS})
# Of dynav it needs the frame types (headers, over Eigen) and AtomicFile
# (dynav::base), not the simulation core.
target_link_libraries(dynav_render
  PUBLIC dynav::base Eigen3::Eigen
  PRIVATE PNG::PNG GIF::GIF Freetype::Freetype ${CMAKE_DL_LIBS})
target_compile_options(dynav_render PRIVATE -Wall -Wextra)
