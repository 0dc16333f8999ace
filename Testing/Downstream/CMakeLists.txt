# SliceCast.Downstream: installs this build into a fresh prefix, then configures, builds and
# runs a separate project (project/) against the installed package with find_package. It
# checks what no test inside the build tree can: the installed headers, library, exported
# targets and package files are complete. The program opens an offscreen VTK window, so
# this test, like the image tests, runs under Xvfb (scripts/test.sh).
add_test(NAME SliceCast.Downstream
  COMMAND "${CMAKE_COMMAND}"
    "-DSLICECAST_BINARY_DIR=${PROJECT_BINARY_DIR}"
    "-DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
    "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DC_COMPILER=${CMAKE_C_COMPILER}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DC_FLAGS=${CMAKE_C_FLAGS}"
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DBUILD_TYPE=$<CONFIG>"
    "-DVTK_DIR=${VTK_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/DownstreamTest.cmake")
set_tests_properties(SliceCast.Downstream PROPERTIES TIMEOUT 600)

# SliceCast.Package.Deb: the same downstream project against the Debian package (cpack -G
# DEB), unpacked into a scratch root with dpkg -x; also the packaged tool and Python module.
if (SLICECAST_DEBIAN_PACKAGE)
  set(python_argument "")
  if (SLICECAST_WRAP_PYTHON)
    set(python_argument "-DPYTHON=${Python3_EXECUTABLE}" "-DPYTHON_PRELOAD=${SLICECAST_PYTHON_PRELOAD}")
  endif ()
  add_test(NAME SliceCast.Package.Deb
    COMMAND "${CMAKE_COMMAND}"
      "-DSLICECAST_BINARY_DIR=${PROJECT_BINARY_DIR}"
      "-DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-work"
      "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
      "-DC_COMPILER=${CMAKE_C_COMPILER}"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DC_FLAGS=${CMAKE_C_FLAGS}"
      "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
      "-DBUILD_TYPE=$<CONFIG>"
      "-DVTK_DIR=${VTK_DIR}"
      "-DCPACK_COMMAND=${CMAKE_CPACK_COMMAND}"
      "-DCOLIN27=${SLICECAST_COLIN27}"
      -DPACKAGE=ON ${python_argument}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/DownstreamTest.cmake")
  set_tests_properties(SliceCast.Package.Deb PROPERTIES TIMEOUT 600)
endif ()
