# Engine unit tests: GoogleTest, no VTK, one binary.
add_executable(SliceCastEngineTests
  LeafSliceRangesTest.cpp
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

# The bench's report (Examples/slicecast/BenchReport.cxx: no VTK), its quality-matched choice.
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(SliceCastBenchReportTests BenchReportTest.cpp
  ${PROJECT_SOURCE_DIR}/Examples/slicecast/BenchReport.cxx)
target_include_directories(SliceCastBenchReportTests PRIVATE ${PROJECT_SOURCE_DIR}/Examples/slicecast)
target_link_libraries(SliceCastBenchReportTests PRIVATE SliceCastEngine nlohmann_json::nlohmann_json
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(SliceCastBenchReportTests DISCOVERY_TIMEOUT 60)
