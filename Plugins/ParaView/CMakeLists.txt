# The SliceCast plugin for ParaView: vtkSliceCastVolumeMapper in a "SliceCast Volume"
# representation of image data, for the GUI, pvbatch and pvserver (under mpiexec each rank
# renders its piece; IceT composites the pieces in visibility order).
#
# A project of its own, built against ParaView's VTK (ParaView 5.11 bundles a VTK 9.2
# snapshot), never in the same configuration as Debian's VTK 9.1 that the main project uses.
# scripts/paraview.sh sets Debian's ParaView up and configures this folder:
#
#   cmake -S Plugins/ParaView -B build-paraview -DParaView_DIR=<paraview-5.11 CMake config>
#
# It compiles the same engine (Module/) and mapper (Rendering/, the module of ../../vtk.module)
# as the main project, into the plugin's library.
cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's VTK exports VTK::mpi, which needs MPI::MPI_C.
project(SliceCastParaView VERSION 0.1.0 LANGUAGES C CXX)

get_filename_component(slicecast_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
include("${slicecast_root}/CMake/SliceCastDefaults.cmake")

# Python before ParaView: its config looks for the interpreter and the embedding library,
# and would otherwise take the first python3 on PATH.
if (NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python that ParaView embeds")
endif ()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
# RemotingViews (the representations) and no Qt component: the plugin has no GUI part.
find_package(ParaView 5.10 REQUIRED COMPONENTS RemotingViews)
message(STATUS "ParaView ${ParaView_VERSION} from ${ParaView_DIR}")
find_package(glm REQUIRED)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# The engine, as the main project builds it (an object library), but none of its tests.
set(SLICECAST_STANDALONE OFF)
add_subdirectory("${slicecast_root}/Module" engine)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/SliceCast/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS slicecast_plugins
  REQUIRES_MODULES slicecast_required_modules)
foreach (module IN LISTS slicecast_required_modules)
  if (NOT TARGET "${module}")
    message(FATAL_ERROR "ParaView from ${ParaView_DIR} lacks ${module}, which the plugin needs")
  endif ()
endforeach ()
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS ${slicecast_plugins})

option(SLICECAST_PARAVIEW_TESTING "Run the plugin's tests (pvbatch, mpiexec, pvserver)" ON)
if (SLICECAST_PARAVIEW_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
