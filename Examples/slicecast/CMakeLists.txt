# Options by CLI11, the benchmark's JSON by nlohmann-json (Debian: libcli11-dev,
# nlohmann-json3-dev), both header-only.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(slicecast slicecast.cxx RenderCommand.cxx BenchCommand.cxx ConvertCommand.cxx BenchReport.cxx BenchScale.cxx
  Progress.cxx)
# The benchmark drives the engine (compiled into the module's library) directly.
target_include_directories(slicecast PRIVATE $<TARGET_PROPERTY:SliceCastEngine,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(slicecast PRIVATE SliceCastOracles SliceCastScene SliceCastIO SliceCastVolPackPeer SliceCastImage
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2 VTK::RenderingVolume VTK::CommonSystem VTK::ImagingCore VTK::IOXML
  CLI11::CLI11 nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS slicecast MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2)
install(TARGETS slicecast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
