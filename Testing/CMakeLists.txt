# ctest runs every test here: core unit tests, filter tests in C++, the Python and pvpython
# tests against the build tree. Benchmarks are built, not run.
find_package(GTest REQUIRED)
include(GoogleTest)

set(POINTDETAIL_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
  CACHE PATH "The real scans the tests read (../shared/data beside the checkout)")
set(POINTDETAIL_CGAL_DATA_DIR "${CMAKE_BINARY_DIR}/cgal-data"
  CACHE PATH "Where the CGAL sample data (package libcgal-demo) is unpacked for tests")

add_library(PointDetailTestingCommon INTERFACE)
target_include_directories(PointDetailTestingCommon INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_compile_definitions(PointDetailTestingCommon INTERFACE
  "POINTDETAIL_SHARED_DATA_DIR=\"${POINTDETAIL_SHARED_DATA_DIR}\"")

add_subdirectory(Core)
add_subdirectory(Filters)
add_subdirectory(Python)
add_subdirectory(Fuzz) # the readers' fuzz targets; here, their regression corpus replayed
if(POINTDETAIL_BUILD_APPLICATIONS)
  add_subdirectory(Application)
  add_subdirectory(Editor)
  add_subdirectory(Survey) # reads models through the application's support library
endif()
if(POINTDETAIL_WITH_PARAVIEW)
  add_subdirectory(ParaView)
  add_subdirectory(Parallel)
endif()
if(POINTDETAIL_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()

# the README's promises about the installed tool, package and plugin (setup.sh installs first)
add_test(NAME install.promises COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Install/test-installed.sh")
# a project built on the installed package (find_package(PointDetail), PointDetail::Filters)
add_test(NAME install.downstream
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Install/test-downstream.sh"
    "${CMAKE_INSTALL_FULL_LIBDIR}/cmake/pointdetail")
set_tests_properties(install.downstream PROPERTIES TIMEOUT 600)

# the house's function sizes (at most 150 lines, a VTK filter's at most 120): see .clang-tidy
add_test(NAME style.function_size
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Style/check_function_size.py" "${PROJECT_SOURCE_DIR}")
