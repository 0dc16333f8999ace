# A project outside SliceCast that uses SliceCast's installed CMake package the way a user
# would. Built and run by the SliceCast.Downstream test (../DownstreamTest.cmake).
cmake_minimum_required(VERSION 3.16)
# C as well as C++: Debian's VTK exports VTK::mpi, which needs MPI::MPI_C.
project(SliceCastDownstream LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(SliceCast REQUIRED)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingVolume
  RenderingOpenGL2 RenderingVolumeOpenGL2)
message(STATUS "SliceCast ${SliceCast_VERSION} from ${SliceCast_DIR}")

add_executable(SliceCastDownstream main.cxx)
target_link_libraries(SliceCastDownstream PRIVATE
  VTK::RenderingSliceCast
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingVolume
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
# RenderingOpenGL2 gives the window, RenderingVolumeOpenGL2 the mapper's display helper.
vtk_module_autoinit(TARGETS SliceCastDownstream MODULES
  VTK::RenderingSliceCast VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
