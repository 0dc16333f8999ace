# Engine unit tests: GoogleTest, no VTK, one binary.
add_executable(SliceCastEngineTests
  BlendModeTest.cpp
  ComponentsTest.cpp
  EngineTestData.cpp
  ImageOrderRendererTest.cpp
  ImageTest.cpp
  LevelOfDetailTest.cpp
  MinMaxOctreeTest.cpp
  OpaqueRunsTest.cpp
  PreIntegrationTest.cpp
  RangeTree2DTest.cpp
  RendererTest.cpp
  SampleDistanceTest.cpp
  ScanlineSamplerTest.cpp
  ShadingTest.cpp
  ViewSetupTest.cpp
  WorkerPoolTest.cpp)
target_link_libraries(SliceCastEngineTests PRIVATE SliceCastEngine SliceCastOracles GTest::gtest GTest::gtest_main)
include(GoogleTest)
# Labelled, for the sanitizer run of scripts/test.sh (ctest -L sanitized).
gtest_discover_tests(SliceCastEngineTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sanitized)

