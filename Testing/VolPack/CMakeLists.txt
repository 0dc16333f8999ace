# SliceCastVolPackTest: the VolPack peer's registration, opacity, mode agreement and errors.
if (NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif ()

add_executable(SliceCastVolPackTest VolPackRendererTest.cxx)
target_link_libraries(SliceCastVolPackTest PRIVATE SliceCastVolPackPeer GTest::gtest_main glm::glm)
add_test(NAME SliceCastVolPackTest COMMAND SliceCastVolPackTest)
