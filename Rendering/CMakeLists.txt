# The VTK glue: vtkSliceCastVolumeMapper, module VTK::RenderingSliceCast (../vtk.module).
# Built by vtk_module_build, from SliceCast's root CMakeLists.txt, standalone or as VTK's
# remote module; the engine (SliceCastEngine, ../Module) is added before. The engine's
# object code is compiled into the same shared library (as sources, not as a link
# dependency, so that the exported module needs nothing more).
# The module is IMPLEMENTABLE (the OpenGL display, ../RenderingOpenGL2, overrides
# vtkSliceCastImageDisplay): its header includes VTK's autoinit header, which VTK's own build
# names and a project outside VTK must (VTK 9.1's vtk_module_add_module takes no argument
# for it).
get_property(slicecast_autoinit_include GLOBAL PROPERTY _vtk_module_autoinit_include)
if (NOT slicecast_autoinit_include)
  set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")
endif ()
vtk_module_add_module(VTK::RenderingSliceCast
  CLASSES vtkSliceCastImageDisplay vtkSliceCastVolumeMapper
  # The engine's door for this repository's benchmark: built, exported, not installed.
  PRIVATE_HEADERS vtkSliceCastEngineAccess.h
  SOURCES $<TARGET_OBJECTS:SliceCastEngine>)
# C++17 for the glue too (it includes the engine's headers), also where the project builds
# with an older standard: VTK 9.1 itself builds with C++11.
vtk_module_compile_features(VTK::RenderingSliceCast PRIVATE cxx_std_17)
vtk_module_include(VTK::RenderingSliceCast
  PRIVATE $<TARGET_PROPERTY:SliceCastEngine,INTERFACE_INCLUDE_DIRECTORIES>)
find_package(Threads REQUIRED)
vtk_module_link(VTK::RenderingSliceCast PRIVATE Threads::Threads)
add_dependencies(RenderingSliceCast SliceCastEngine)
