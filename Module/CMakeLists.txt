# The engine: C++17 and GLM only. An object library, so that its code goes into the VTK
# module's shared library and, unchanged, into the unit tests and tools that need no VTK.
set(engine_sources
  Image.cpp
  ImageOrderRenderer.cpp
  MinMaxOctree.cpp
  ObjectOrderRenderer.cpp
  OpaqueRuns.cpp
  PerRayRenderer.cpp
  RangeTree2D.cpp
  Scalars.cpp
  ScanlineSamplerAVX2.cpp
  Shading.cpp
  TransferFunction.cpp
  ViewSetup.cpp
  Volume.cpp
  VolumeScene.cpp
  WorkerPool.cpp)
set(engine_headers
  ExtremeTiles.h
  Image.h
  ImageOrderRenderer.h
  IntensityProjection.h
  MinMaxOctree.h
  OpaqueRuns.h
  RangeTree2D.h
  Renderer.h
  Scalars.h
  ScanlineSampler.h
  SegmentScanner.h
  Shading.h
  SliceResampler.h
  TransferFunction.h
  ViewSetup.h
  Volume.h
  WorkerPool.h)

add_library(SliceCastEngine OBJECT ${engine_sources})
set_target_properties(SliceCastEngine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# No fused multiply-adds, even under -march=native: the AVX2 and scalar kernels must round
# alike (ScanlineSampler.h).
target_compile_options(SliceCastEngine PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
target_compile_features(SliceCastEngine PUBLIC cxx_std_17)
target_include_directories(SliceCastEngine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/SliceCast/Engine>)
find_package(Threads REQUIRED)
target_link_libraries(SliceCastEngine PUBLIC glm::glm Threads::Threads)

install(FILES ${engine_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/SliceCast/Engine COMPONENT development)
