# The plugin's three modules, in one namespace (ParaView asks it of a plugin's modules):
#  - VTK::RenderingSliceCast, the mapper, from the repository's own descriptor (../../../vtk.module,
#    through its link in Rendering/), built from the same sources as the main project's;
#  - VTK::RenderingSliceCastOpenGL2, the mapper's OpenGL display (../../../RenderingOpenGL2),
#    the same sources too;
#  - VTK::RemotingSliceCast, the representation that puts the mapper in ParaView. Its
#    descriptor is not named vtk.module: VTK's own build, with this repository as its remote
#    module, looks for files of that name in every folder of Remote/ and would take it as a
#    VTK module that needs ParaView.
vtk_module_scan(
  MODULE_FILES
    "${slicecast_root}/Rendering/RenderingSliceCast.module"
    "${slicecast_root}/RenderingOpenGL2/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/RemotingSliceCast.module"
  REQUEST_MODULES VTK::RenderingSliceCast VTK::RenderingSliceCastOpenGL2 VTK::RemotingSliceCast
  PROVIDES_MODULES slicecast_modules
  ENABLE_TESTS OFF)
# Static, into the plugin's one library (SliceCast.so, position independent): nothing that
# could collide with the main project's libvtkRenderingSliceCast, which is built for VTK 9.1.
set(BUILD_SHARED_LIBS OFF)
vtk_module_build(MODULES ${slicecast_modules})
set(BUILD_SHARED_LIBS ON)

paraview_add_plugin(SliceCast
  VERSION "${PROJECT_VERSION}"
  MODULES ${slicecast_modules}
  XML_DOCUMENTATION OFF)
