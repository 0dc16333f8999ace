# The slicecast command-line tool.
add_subdirectory(slicecast)
