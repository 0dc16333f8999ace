# The engine: C++17 and GLM only. An object library, so that its code goes into the VTK
# module's shared library and, unchanged, into the unit tests and tools that need no VTK.
set(engine_sources
  ChannelExtremes.cpp
  Frame.cpp
  FrameCounters.cpp
  Image.cpp
  LeafRecords.cpp
  MinMaxOctree.cpp
  ObjectOrderRenderer.cpp
  OpaqueRuns.cpp
  RangeTree2D.cpp
  Scalars.cpp
  ScanlineSamplerAVX2.cpp
  Shading.cpp
  TransferFunction.cpp
  Traversal.cpp
  ViewSetup.cpp
  Volume.cpp
  VolumeScene.cpp
  WorkerPool.cpp)
# The headers a caller of Renderer.h reaches, installed for programs that drive the engine.
# Traversal.h and Compositors.h are the object-order renderer's own.
set(engine_headers
  ChannelExtremes.h
  ExtremeTiles.h
  Frame.h
  FrameCounters.h
  Image.h
  IntensityProjection.h
  LeafRecords.h
  MinMaxOctree.h
  ObjectOrderRenderer.h
  OpaqueRuns.h
  RangeTree2D.h
  RenderSettings.h
  Renderer.h
  Scalars.h
  ScanlineSampler.h
  SegmentScanner.h
  Shading.h
  SliceResampler.h
  TransferFunction.h
  ViewSetup.h
  Volume.h
  VolumeScene.h
  WorkerPool.h)

# No fused multiply-adds, even under -march=native: the AVX2 and scalar kernels must round
# alike (ScanlineSampler.h), and the oracles as the renderer.
set(engine_options $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

add_library(SliceCastEngine OBJECT ${engine_sources})
set_target_properties(SliceCastEngine PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SliceCastEngine PRIVATE ${engine_options})
target_compile_features(SliceCastEngine PUBLIC cxx_std_17)
target_include_directories(SliceCastEngine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/SliceCast/Engine>)
find_package(Threads REQUIRED)
target_link_libraries(SliceCastEngine PUBLIC glm::glm Threads::Threads)

if (SLICECAST_STANDALONE)
  install(FILES ${engine_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/SliceCast/Engine COMPONENT development)
endif ()

# The oracles of the tests and the benchmark (the per-ray walk, the image-order octree-3D
# renderer, the fine reference), kept out of the library users link. They call the engine but
# do not carry it: a program links them with the engine's objects (the unit tests) or with the
# module's library, which holds the engine (the tool and its benchmark).
if (SLICECAST_STANDALONE AND (SLICECAST_BUILD_TESTING OR SLICECAST_BUILD_EXAMPLES))
  add_library(SliceCastOracles STATIC ImageOrderRenderer.cpp PerRayRenderer.cpp)
  set_target_properties(SliceCastOracles PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(SliceCastOracles PRIVATE ${engine_options})
  target_compile_features(SliceCastOracles PUBLIC cxx_std_17)
  target_include_directories(SliceCastOracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(SliceCastOracles PUBLIC glm::glm Threads::Threads)
endif ()
