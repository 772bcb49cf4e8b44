# Command-line tool and editor, on the shared support library (files, offscreen rendering, VTK
# message capture), which the tests use too.
add_subdirectory(Support)
if(POINTDETAIL_BUILD_APPLICATIONS)
  add_subdirectory(CommandLine)
  add_subdirectory(Editor)
endif()
