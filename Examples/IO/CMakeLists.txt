# SliceCastIO: slicecast::ReadVolume and the format readers behind it.
# The parent project has already found VTK, libarchive (Debian: libarchive-dev), which
# reads InVesalius projects (gzipped tar), and zlib, with which the MetaImage check inflates
# compressed data before VTK's reader does.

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
    ZLIB::ZLIB
)
