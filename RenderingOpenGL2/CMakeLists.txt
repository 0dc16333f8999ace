# VTK::RenderingSliceCastOpenGL2 (vtk.module here): vtkOpenGLSliceCastImageDisplay, registered
# as the object-factory override of vtkSliceCastImageDisplay. Built by vtk_module_build, from
# SliceCast's root CMakeLists.txt or from VTK's own build.
vtk_object_factory_declare(
  BASE vtkSliceCastImageDisplay
  OVERRIDE vtkOpenGLSliceCastImageDisplay)
vtk_object_factory_configure(
  SOURCE_FILE slicecast_factory_source
  HEADER_FILE slicecast_factory_header
  EXPORT_MACRO "VTKRENDERINGSLICECASTOPENGL2_EXPORT")
vtk_module_add_module(VTK::RenderingSliceCastOpenGL2
  CLASSES vtkOpenGLSliceCastImageDisplay
  SOURCES ${slicecast_factory_source}
  PRIVATE_HEADERS ${slicecast_factory_header})
