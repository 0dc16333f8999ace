add_executable(slicecast slicecast.cxx RenderCommand.cxx)
target_link_libraries(slicecast PRIVATE SliceCastScene SliceCastIO PkgConfig::OpenImageIO
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingVolume VTK::CommonSystem)
vtk_module_autoinit(TARGETS slicecast MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
install(TARGETS slicecast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
