# SliceCastIO: slicecast::ReadVolume and the format readers behind it.
# The parent project has already found VTK and libarchive (Debian: libarchive-dev), which
# reads InVesalius projects (gzipped tar).

add_library(SliceCastIO STATIC
  VolumeReaders.cxx
  DenReader.cxx
  InVesaliusReader.cxx
  PayloadCheck.cxx
)
target_include_directories(SliceCastIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(SliceCastIO PUBLIC cxx_std_17)
set_target_properties(SliceCastIO PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(SliceCastIO
  PUBLIC
    VTK::CommonCore
    VTK::CommonDataModel
  PRIVATE
    VTK::CommonExecutionModel
    VTK::CommonMisc
    VTK::IOImage
    VTK::IOXML
    VTK::IOXMLParser
    LibArchive::LibArchive
)
