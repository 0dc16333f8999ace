# SliceCastVolPackPeer: Lacroute's shear-warp renderer (the system VolPack library) behind
# a small interface, so benchmarks can render the same scene and view as SliceCast.
find_library(VOLPACK_LIBRARY volpack)
find_path(VOLPACK_INCLUDE_DIR volpack.h)
if (NOT VOLPACK_LIBRARY OR NOT VOLPACK_INCLUDE_DIR)
  message(FATAL_ERROR "VolPack not found (Debian: libvolpack1-dev)")
endif ()

add_library(SliceCastVolPackPeer STATIC VolPackRenderer.cxx VolPackRenderer.h)
set_target_properties(SliceCastVolPackPeer PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(SliceCastVolPackPeer PUBLIC cxx_std_17)
target_include_directories(SliceCastVolPackPeer
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${VOLPACK_INCLUDE_DIR}")
target_link_libraries(SliceCastVolPackPeer PRIVATE "${VOLPACK_LIBRARY}" glm::glm)
