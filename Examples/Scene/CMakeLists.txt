# SliceCastScene: presets, mappers by name, cameras and window set-up shared by the tool,
# the image tests and the benchmarks.
add_library(SliceCastScene STATIC SceneSetup.cxx)
target_include_directories(SliceCastScene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(SliceCastScene
  PUBLIC VTK::RenderingSliceCast VTK::RenderingVolume VTK::CommonDataModel VTK::RenderingCore
  PRIVATE VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2 VTK::CommonColor)
vtk_module_autoinit(TARGETS SliceCastScene MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2)
