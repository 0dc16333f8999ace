add_executable(slicecast slicecast.cxx RenderCommand.cxx BenchCommand.cxx Progress.cxx)
# The benchmark drives the engine (compiled into the module's library) directly.
target_include_directories(slicecast PRIVATE $<TARGET_PROPERTY:SliceCastEngine,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(slicecast PRIVATE SliceCastOracles SliceCastScene SliceCastIO SliceCastVolPackPeer SliceCastImage
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingVolume VTK::CommonSystem)
vtk_module_autoinit(TARGETS slicecast MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
install(TARGETS slicecast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
