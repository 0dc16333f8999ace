# slicecast-view: the interactive example (level of detail while dragging).
add_executable(slicecast-view slicecast-view.cxx)
target_link_libraries(slicecast-view PRIVATE SliceCastScene SliceCastIO
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS slicecast-view MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle)
install(TARGETS slicecast-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
