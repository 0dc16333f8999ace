# The tests of the standalone project. VTK's own build, which may add this folder as the
# remote module's tests (VTK_BUILD_TESTING), builds none of them: they need the project's
# engine tests, tool and data (scripts/check-remote-module.sh checks the remote module).
if (NOT SLICECAST_STANDALONE)
  return ()
endif ()
find_package(GTest REQUIRED)

# The tree's format (Format.cmake), which .clang-format states and this checks.
find_program(SLICECAST_CLANG_FORMAT NAMES clang-format-14 DOC "clang-format 14, Debian 12's")
add_test(NAME SliceCast.Format
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DCLANG_FORMAT=${SLICECAST_CLANG_FORMAT}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/Format.cmake)
# Built with AddressSanitizer (CMakePresets.json's asan), the Python module needs the
# sanitizer's runtime loaded first, which Debian's Python is not built with: the Python tests
# preload it.
set(SLICECAST_PYTHON_PRELOAD "")
if (SLICECAST_WRAP_PYTHON AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE SLICECAST_PYTHON_PRELOAD OUTPUT_STRIP_TRAILING_WHITESPACE)
  if (NOT IS_ABSOLUTE "${SLICECAST_PYTHON_PRELOAD}" OR NOT EXISTS "${SLICECAST_PYTHON_PRELOAD}")
    message(FATAL_ERROR "Python tests under ASan: ${CMAKE_CXX_COMPILER} has no libasan.so")
  endif ()
endif ()
add_subdirectory(Unit)
add_subdirectory(Rendering)
add_subdirectory(IO)
add_subdirectory(VolPack)
add_subdirectory(Downstream)
if (SLICECAST_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
