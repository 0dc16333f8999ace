# What every SliceCast project sets after project(): the main one (../CMakeLists.txt) and the
# ParaView plugin's (../Plugins/ParaView). C++17, no compiler extensions, Release unless told.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
