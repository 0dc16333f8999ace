find_package(GTest REQUIRED)
add_subdirectory(Unit)
add_subdirectory(Rendering)
add_subdirectory(IO)
