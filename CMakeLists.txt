# SliceCast: a VTK volume mapper that renders by object-order ray casting with 2D resampling.
#
# Two ways in, both from the module's descriptor, vtk.module, here at the root:
#  - standalone (`cmake -S .`, what the README and CI do): this file is the project; it
#    finds VTK and builds the module (Rendering/, with the engine of Module/), the tool,
#    the examples, the tests and the packages;
#  - as a remote module of VTK (this repository as Remote/SliceCast of a VTK source tree,
#    -DVTK_MODULE_ENABLE_VTK_RenderingSliceCast=YES): VTK's scan finds vtk.module and its
#    vtk_module_build adds this folder; then only the module is built (scripts/
#    check-remote-module.sh builds it so in CI).
cmake_minimum_required(VERSION 3.16)

if (NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  # Added by VTK's vtk_module_build: the module and the engine it carries, nothing else.
  if (NOT TARGET glm::glm)
    find_package(glm REQUIRED)
  endif ()
  add_subdirectory(Module)
  add_subdirectory(Rendering)
  return ()
endif ()

# C as well as C++: Debian's VTK exports VTK::mpi, which needs MPI::MPI_C.
project(SliceCast VERSION 0.1.0 LANGUAGES C CXX)
set(SLICECAST_STANDALONE ON)

include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/SliceCastDefaults.cmake")

option(SLICECAST_BUILD_TESTING "Build the unit and image tests" ON)
option(SLICECAST_BUILD_EXAMPLES "Build the slicecast command-line tool" ON)
option(SLICECAST_BUILD_FUZZERS "Build the libFuzzer targets of Testing/Fuzz (Clang; scripts/fuzz.sh)" OFF)

include(GNUInstallDirs)
find_package(glm REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  RenderingCore RenderingVolume RenderingVolumeOpenGL2 RenderingOpenGL2
  CommonMisc ImagingCore IOImage IOXML IOXMLParser IOLegacy InteractionStyle TestingRendering
  OPTIONAL_COMPONENTS RenderingFreeType) # the viewer's on-screen text
# Either Debian's libvtk9-dev (X, the default) or the OSMesa VTK of
# scripts/build-osmesa-vtk.sh (-DVTK_DIR=PREFIX/lib/cmake/vtk-9.1), whose config sets
# VTK_OPENGL_HAS_OSMESA and its own GLEW.
if (VTK_OPENGL_HAS_OSMESA)
  message(STATUS "VTK ${VTK_VERSION} for OSMesa (no X) from ${VTK_DIR}, GLEW ${GLEW_LIBRARY}")
else ()
  message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")
endif ()

# Debian's own VTK (under /usr), which a Debian package of SliceCast can depend on (CPack,
# at the end).
string(FIND "${VTK_DIR}" "/usr/" slicecast_vtk_in_usr)
if (slicecast_vtk_in_usr EQUAL 0)
  set(SLICECAST_DEBIAN_PACKAGE ON)
else ()
  set(SLICECAST_DEBIAN_PACKAGE OFF)
endif ()

# Image files of the tool and the image tests go through OpenImageIO, or through VTK's PNG
# reader and writer. Debian's OpenImageIO links ffmpeg and OpenCV, which load the X
# libraries, so a VTK for OSMesa defaults to VTK's PNG: the headless build loads no X.
if (VTK_OPENGL_HAS_OSMESA)
  set(slicecast_default_oiio OFF)
else ()
  set(slicecast_default_oiio ON)
endif ()
option(SLICECAST_USE_OPENIMAGEIO "Read and write the tool's and tests' images with OpenImageIO (else VTK's PNG reader and writer)"
  ${slicecast_default_oiio})

# Python: the module wrapped with VTK's own wrapping, as `slicecast` (Wrapping/Python), for
# the Python that VTK was wrapped for (Debian's python3-vtk9: /usr/bin/python3, not
# whatever python3 comes first on PATH). Only where VTK itself has Python wrapping.
option(SLICECAST_WRAP_PYTHON "Wrap the module for Python (needs a VTK with Python wrapping)"
  "${VTK_WRAP_PYTHON}")
if (SLICECAST_WRAP_PYTHON)
  if (NOT VTK_WRAP_PYTHON)
    message(FATAL_ERROR "SLICECAST_WRAP_PYTHON is on, but VTK ${VTK_VERSION} from ${VTK_DIR} has no Python wrapping")
  endif ()
  if (NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python that VTK is wrapped for")
  endif ()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  message(STATUS "Python wrapping for ${Python3_EXECUTABLE} (${Python3_VERSION})")
endif ()

# Shared libraries: vtk_module_add_module follows BUILD_SHARED_LIBS. Installed programs
# find the library next to them.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# ... and a VTK outside the system's folders (the OSMesa one) where it was linked.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# The engine (Module/) knows nothing of VTK.
add_subdirectory(Module)

# The VTK module. vtk_module_build adds the folder of the descriptor it was given as the
# module's; for VTK's own build that is this root (see the top of this file), but this root
# is already the project, so the standalone scan reads the descriptor through a link in
# Rendering/, whose CMakeLists.txt then builds the module: one descriptor for both builds.
# The OpenGL display (RenderingOpenGL2/vtk.module) is a module of its own, found the same way
# by both builds.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/RenderingSliceCast.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/RenderingOpenGL2/vtk.module"
  REQUEST_MODULES VTK::RenderingSliceCast VTK::RenderingSliceCastOpenGL2
  PROVIDES_MODULES slicecast_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${slicecast_modules}
  INSTALL_EXPORT SliceCast
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/SliceCast"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SliceCast"
  VERSION "${PROJECT_VERSION}"
  # "0" alone would read as false to vtk_module_build and be dropped.
  SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  ENABLE_WRAPPING ${SLICECAST_WRAP_PYTHON})
if (SLICECAST_WRAP_PYTHON)
  # Installed where Debian's Python looks (VTK_PYTHONPATH: lib/python3/dist-packages); in
  # the build tree under the same path, which the Python tests put on PYTHONPATH.
  set(SLICECAST_PYTHON_DESTINATION "${VTK_PYTHONPATH}")
  vtk_module_wrap_python(
    MODULES ${slicecast_modules}
    TARGET SliceCast::Python
    WRAPPED_MODULES slicecast_python_modules
    PYTHON_PACKAGE slicecast
    MODULE_DESTINATION "${SLICECAST_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    SOABI "${Python3_SOABI}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF)
  # The package's own Python, beside the wrapped module (vtk_module_add_python_package
  # works only inside the module's folder).
  configure_file(Wrapping/Python/slicecast/__init__.py
    "${CMAKE_BINARY_DIR}/${SLICECAST_PYTHON_DESTINATION}/slicecast/__init__.py" COPYONLY)
  install(FILES Wrapping/Python/slicecast/__init__.py
    DESTINATION "${SLICECAST_PYTHON_DESTINATION}/slicecast" COMPONENT python)
endif ()

# The license (VTK 9.1's vtk.module cannot name it: see there).
install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/doc/slicecast" COMPONENT runtime)

# The CMake package: find_package(SliceCast) gives VTK::RenderingSliceCast.
include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/SliceCastConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/SliceCastConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SliceCast")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/SliceCastConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/SliceCastConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/SliceCastConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SliceCast")

if (SLICECAST_BUILD_EXAMPLES OR SLICECAST_BUILD_TESTING OR SLICECAST_BUILD_FUZZERS)
  if (SLICECAST_USE_OPENIMAGEIO)
    find_package(PkgConfig REQUIRED)
    # OpenImageIO's own CMake config is unreliable on Debian 12; its pkg-config module is not.
    pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
  endif ()
  find_package(ZLIB REQUIRED) # the reader tests write gzip files
  find_package(LibArchive REQUIRED) # InVesalius projects (gzipped tar)
  add_subdirectory(Examples/IO)
  add_subdirectory(Examples/Image)
  add_subdirectory(Examples/Scene)
  add_subdirectory(Examples/VolPack) # the shear-warp peer of the benchmark
endif ()
if (SLICECAST_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()
if (SLICECAST_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
if (SLICECAST_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(Testing/Fuzz)
endif ()

# A Debian package of everything installed (library, headers, CMake package, Python module,
# the slicecast and slicecast-view programs): `cpack -G DEB` in the build folder. Only
# against Debian's own VTK (a package cannot depend on a VTK in someone's home folder). It
# installs under /usr, the library in /usr/lib; dpkg-shlibdeps works out the libraries'
# packages (libvtk9.1, libopenimageio2.4, ...), and the rest are named.
if (SLICECAST_DEBIAN_PACKAGE)
  set(CPACK_PACKAGE_NAME slicecast)
  set(CPACK_PACKAGE_VENDOR "SliceCast")
  set(CPACK_PACKAGE_CONTACT "SliceCast developers <slicecast@localhost>")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "CPU volume mapper for VTK: object-order ray casting with 2D resampling")
  set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_GENERATOR DEB)
  set(CPACK_STRIP_FILES ON)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  # The package's own library, for dpkg-shlibdeps' look at the programs that link it.
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/lib")
  # Not found by dpkg-shlibdeps: the CMake package needs VTK's, the Python module VTK's Python.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libvtk9-dev (>= 9.1), python3-vtk9 (>= 9.1), python3")
  include(CPack)
endif ()
