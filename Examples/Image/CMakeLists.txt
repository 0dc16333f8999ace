# SliceCastImage: image files (ImageFile.h) and image quality figures (ImageQuality.h) for
# the slicecast tool and the image tests. The parent project has found VTK, and OpenImageIO
# where SLICECAST_USE_OPENIMAGEIO is on.
add_library(SliceCastImage STATIC ImageFile.cxx ImageQuality.cxx)
target_include_directories(SliceCastImage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(SliceCastImage PUBLIC cxx_std_17)
if (SLICECAST_USE_OPENIMAGEIO)
  target_compile_definitions(SliceCastImage PRIVATE SLICECAST_USE_OPENIMAGEIO)
  target_link_libraries(SliceCastImage PRIVATE PkgConfig::OpenImageIO)
else ()
  target_link_libraries(SliceCastImage PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
endif ()
