# A project outside SliceCast that uses it the way a user would. Built and run by the
# SliceCast.Downstream and SliceCast.Package.Deb tests (../DownstreamTest.cmake) against the
# installed CMake package, and by scripts/check-remote-module.sh against a VTK that carries
# SliceCast as a remote module (SLICECAST_FROM_VTK).
cmake_minimum_required(VERSION 3.16)
# C as well as C++: Debian's VTK exports VTK::mpi, which needs MPI::MPI_C.
project(SliceCastDownstream LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

option(SLICECAST_FROM_VTK "Take VTK::RenderingSliceCast from VTK itself (a remote module)" OFF)

# The program's own VTK first, with a module SliceCast does not need (CommonSystem, for
# vtkTimerLog): it links ${VTK_LIBRARIES}, as many VTK programs do. RenderingOpenGL2 gives
# the window, RenderingVolumeOpenGL2 the display helper (the fixed-point mapper's, which
# SliceCast falls back to), and SliceCast's RenderingSliceCastOpenGL2 the mapper's own
# display.
set(components CommonCore CommonDataModel CommonSystem RenderingCore RenderingVolume
  RenderingOpenGL2 RenderingVolumeOpenGL2)
if (SLICECAST_FROM_VTK)
  list(APPEND components RenderingSliceCast RenderingSliceCastOpenGL2)
endif ()
find_package(VTK REQUIRED COMPONENTS ${components})
message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")

if (NOT SLICECAST_FROM_VTK)
  # Then SliceCast's package, which must leave the program's variables as they were.
  set(watched VTK_LIBRARIES VTK_FOUND VTK_VERSION VTK_DIR)
  foreach (var IN LISTS watched)
    set(before_${var} "${${var}}")
  endforeach ()
  find_package(SliceCast REQUIRED)
  foreach (var IN LISTS watched)
    if (NOT "${${var}}" STREQUAL "${before_${var}}")
      message(FATAL_ERROR "find_package(SliceCast) changed ${var}: '${before_${var}}' became '${${var}}'")
    endif ()
  endforeach ()
  message(STATUS "SliceCast ${SliceCast_VERSION} from ${SliceCast_DIR}")
endif ()

add_executable(SliceCastDownstream main.cxx)
target_link_libraries(SliceCastDownstream PRIVATE ${VTK_LIBRARIES} VTK::RenderingSliceCast
  VTK::RenderingSliceCastOpenGL2)
vtk_module_autoinit(TARGETS SliceCastDownstream MODULES ${VTK_LIBRARIES} VTK::RenderingSliceCast
  VTK::RenderingSliceCastOpenGL2)
