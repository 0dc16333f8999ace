# The slicecast command-line tool and the interactive example.
add_subdirectory(slicecast)
add_subdirectory(Interactive)
