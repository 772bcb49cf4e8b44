# Command-line tool and editor, on the shared support library (files, offscreen rendering).
add_subdirectory(Support)
add_subdirectory(CommandLine)
add_subdirectory(Editor)
