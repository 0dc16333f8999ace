# slicecast-view: the interactive example (both mappers, presets, level of detail while
# dragging, the frame rate on screen). The on-screen text needs VTK's FreeType module, which
# the minimal OSMesa VTK lacks; there the line goes into the window's title instead.
add_executable(slicecast-view slicecast-view.cxx)
target_link_libraries(slicecast-view PRIVATE SliceCastScene SliceCastIO
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2 VTK::RenderingVolume VTK::InteractionStyle)
set(view_modules VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2 VTK::InteractionStyle)
if (TARGET VTK::RenderingFreeType)
  target_compile_definitions(slicecast-view PRIVATE SLICECAST_VIEW_TEXT)
  target_link_libraries(slicecast-view PRIVATE VTK::RenderingFreeType)
  list(APPEND view_modules VTK::RenderingFreeType)
endif ()
vtk_module_autoinit(TARGETS slicecast-view MODULES ${view_modules})
install(TARGETS slicecast-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
