# Writes OUTPUT (a C++ file) with dynav's version and the source commit.
# Run at every build (see CMakeLists.txt), so the commit is never stale;
# configure_file rewrites OUTPUT only when its text changes, so an unchanged
# commit rebuilds nothing. Outside a git checkout the commit is "unknown"
# unless DYNAV_SOURCE_COMMIT is given (e.g. by a release tarball's build).
if(DYNAV_SOURCE_COMMIT)
  set(commit "${DYNAV_SOURCE_COMMIT}")
else()
  execute_process(
    COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET RESULT_VARIABLE git_status)
  if(NOT git_status EQUAL 0 OR commit STREQUAL "")
    set(commit "unknown")
  endif()
endif()
set(DYNAV_BUILD_VERSION "${VERSION}")
set(DYNAV_BUILD_COMMIT "${commit}")
configure_file("${SOURCE_DIR}/cmake/build_info.cc.in" "${OUTPUT}" @ONLY)
