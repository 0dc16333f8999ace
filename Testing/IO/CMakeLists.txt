# SliceCastReadersTest: slicecast::ReadVolume against procedural volumes of
# every format, the real data sets of DATA.md when installed, and bad input.
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
if(NOT TARGET ZLIB::ZLIB)
  find_package(ZLIB REQUIRED)
endif()

add_executable(SliceCastReadersTest ReadersTest.cxx)
target_link_libraries(SliceCastReadersTest PRIVATE
  SliceCastIO
  GTest::gtest_main
  VTK::IOImage
  VTK::IOXML
  ZLIB::ZLIB
  LibArchive::LibArchive
)
add_test(NAME SliceCastReadersTest COMMAND SliceCastReadersTest)
# Run again under ASan and UBSan by scripts/test.sh (ctest -L sanitized).
set_tests_properties(SliceCastReadersTest PROPERTIES LABELS sanitized)

# SliceCastImageFileTest: the tool's and the image tests' image files, either back end.
add_executable(SliceCastImageFileTest ImageFileTest.cxx)
target_link_libraries(SliceCastImageFileTest PRIVATE SliceCastImage GTest::gtest_main)
add_test(NAME SliceCastImageFileTest COMMAND SliceCastImageFileTest)
