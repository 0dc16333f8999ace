# Run by the SliceCast.Downstream test as cmake -P. Each step must succeed:
#   1. cmake --install <SliceCast build> --prefix <work>/prefix   (a fresh, empty prefix);
#      with -DPACKAGE=ON (SliceCast.Package.Deb) instead cpack -G DEB, a check of the
#      package's dependencies and files, and dpkg -x into <work>/root, the prefix <work>/root/usr
#   2. configure project/ with -DCMAKE_PREFIX_PATH=<work>/prefix -G Ninja, and the VTK that
#      SliceCast was built with (-DVTK_DIR), as a user of a VTK outside /usr names it
#   3. check that find_package(SliceCast) found the installed package, not another one
#   4. build it, 5. run it; with PACKAGE, also the packaged slicecast tool (-DCOLIN27) and,
#      with -DPYTHON, an import of the packaged Python module
# The compilers, flags and build type of the SliceCast build are passed on, so that a
# sanitizer build links its downstream program with the same runtime.
cmake_minimum_required(VERSION 3.16)

foreach (var IN ITEMS SLICECAST_BINARY_DIR DOWNSTREAM_SOURCE_DIR WORK_DIR)
  if (NOT ${var})
    message(FATAL_ERROR "DownstreamTest.cmake needs -D${var}=...")
  endif ()
endforeach ()
if (NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif ()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run_step name)
  message(STATUS "SliceCast.Downstream: ${name}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "SliceCast.Downstream: ${name} failed (${result})")
  endif ()
endfunction()

if (PACKAGE)
  # The Debian package instead: built with cpack, unpacked into a scratch root with
  # dpkg -x; the prefix is that root's /usr.
  set(root "${WORK_DIR}/root")
  set(prefix "${root}/usr")
  run_step("cpack -G DEB" "${CPACK_COMMAND}" -G DEB -B "${WORK_DIR}/package"
    --config "${SLICECAST_BINARY_DIR}/CPackConfig.cmake")
  file(GLOB deb "${WORK_DIR}/package/*.deb")
  list(LENGTH deb count)
  if (NOT count EQUAL 1)
    message(FATAL_ERROR "SliceCast.Downstream: cpack made ${count} .deb files: ${deb}")
  endif ()
  execute_process(COMMAND dpkg-deb --field "${deb}" Package Version Depends
    OUTPUT_VARIABLE fields RESULT_VARIABLE rc)
  message(STATUS "${deb}:\n${fields}")
  foreach (dependency IN ITEMS libvtk9.1 libvtk9-dev python3-vtk9)
    if (NOT fields MATCHES "[ ,]${dependency}[ ,(]")
      message(FATAL_ERROR "SliceCast.Downstream: the package does not depend on ${dependency}")
    endif ()
  endforeach ()
  execute_process(COMMAND dpkg-deb --contents "${deb}" OUTPUT_VARIABLE contents RESULT_VARIABLE rc)
  set(packaged ./usr/bin/slicecast ./usr/include/SliceCast/vtkSliceCastVolumeMapper.h
    ./usr/lib/cmake/SliceCast/SliceCastConfig.cmake ./usr/lib/libvtkRenderingSliceCast.so
    ./usr/share/doc/slicecast/LICENSE)
  if (PYTHON) # a build with the Python wrapping
    list(APPEND packaged ./usr/lib/python3/dist-packages/slicecast/__init__.py)
  endif ()
  foreach (file IN LISTS packaged)
    string(FIND "${contents}" "${file}" at)
    if (at LESS 0)
      message(FATAL_ERROR "SliceCast.Downstream: the package holds no ${file}")
    endif ()
  endforeach ()
  run_step("dpkg -x into ${root}" dpkg -x "${deb}" "${root}")
else ()
  run_step("install into ${prefix}"
    "${CMAKE_COMMAND}" --install "${SLICECAST_BINARY_DIR}" --prefix "${prefix}"
      --config "${BUILD_TYPE}")
endif ()

set(configure_args -G Ninja -S "${DOWNSTREAM_SOURCE_DIR}" -B "${build}"
  "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  # Only the fresh prefix may provide SliceCast: no package registries.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
foreach (pair IN ITEMS VTK_DIR:VTK_DIR MAKE_PROGRAM:CMAKE_MAKE_PROGRAM C_COMPILER:CMAKE_C_COMPILER
    CXX_COMPILER:CMAKE_CXX_COMPILER C_FLAGS:CMAKE_C_FLAGS CXX_FLAGS:CMAKE_CXX_FLAGS)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  if (NOT "${${from}}" STREQUAL "")
    list(APPEND configure_args "-D${to}=${${from}}")
  endif ()
endforeach ()
run_step("configure" "${CMAKE_COMMAND}" ${configure_args})

# The package must come from the prefix just installed, not from a build tree or /usr.
file(STRINGS "${build}/CMakeCache.txt" found REGEX "^SliceCast_DIR:")
string(REGEX REPLACE "^SliceCast_DIR:[A-Z]+=" "" found "${found}")
get_filename_component(real_prefix "${prefix}" REALPATH)
get_filename_component(found "${found}" REALPATH)
string(FIND "${found}/" "${real_prefix}/" at)
if (NOT at EQUAL 0)
  message(FATAL_ERROR "SliceCast.Downstream: SliceCast was found in ${found}, not in ${prefix}")
endif ()

run_step("build" "${CMAKE_COMMAND}" --build "${build}")
run_step("run" "${build}/SliceCastDownstream")

if (PACKAGE)
  # The package's programs and Python module, from the scratch root.
  run_step("slicecast from the package" "${prefix}/bin/slicecast" render "${COLIN27}" --no-gl
    --size 64 -o "${WORK_DIR}/package-render.png")
  if (PYTHON)
    set(preload "")
    if (PYTHON_PRELOAD)
      set(preload "LD_PRELOAD=${PYTHON_PRELOAD}") # a sanitized build's runtime
    endif ()
    run_step("Python module from the package" "${CMAKE_COMMAND}" -E env ${preload}
      "PYTHONPATH=${prefix}/lib/python3/dist-packages" "${PYTHON}" -c
      "import slicecast; from slicecast import vtkSliceCastVolumeMapper as M; assert slicecast.__file__.startswith('${prefix}/'), slicecast.__file__; print(M().GetClassName(), 'from', slicecast.__file__)")
  endif ()
endif ()
