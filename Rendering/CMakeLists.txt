# The VTK glue: vtkSliceCastVolumeMapper. Built by vtk_module_build from the root's
# vtk.module. The engine's object code is compiled into the same shared library (as
# sources, not as a link dependency, so that the exported module needs nothing more).
vtk_module_add_module(VTK::RenderingSliceCast
  CLASSES vtkSliceCastVolumeMapper
  SOURCES $<TARGET_OBJECTS:SliceCastEngine>)
vtk_module_include(VTK::RenderingSliceCast
  PRIVATE $<TARGET_PROPERTY:SliceCastEngine,INTERFACE_INCLUDE_DIRECTORIES>)
find_package(Threads REQUIRED)
vtk_module_link(VTK::RenderingSliceCast PRIVATE Threads::Threads)
add_dependencies(RenderingSliceCast SliceCastEngine)
