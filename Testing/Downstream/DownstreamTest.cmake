# Run by the SliceCast.Downstream test as cmake -P. Each step must succeed:
#   1. cmake --install <SliceCast build> --prefix <work>/prefix   (a fresh, empty prefix)
#   2. configure project/ with -DCMAKE_PREFIX_PATH=<work>/prefix -G Ninja
#   3. check that find_package(SliceCast) found the installed package, not another one
#   4. build it, 5. run it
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

run_step("install into ${prefix}"
  "${CMAKE_COMMAND}" --install "${SLICECAST_BINARY_DIR}" --prefix "${prefix}"
    --config "${BUILD_TYPE}")

set(configure_args -G Ninja -S "${DOWNSTREAM_SOURCE_DIR}" -B "${build}"
  "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  # Only the fresh prefix may provide SliceCast: no package registries.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
foreach (pair IN ITEMS MAKE_PROGRAM:CMAKE_MAKE_PROGRAM C_COMPILER:CMAKE_C_COMPILER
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
