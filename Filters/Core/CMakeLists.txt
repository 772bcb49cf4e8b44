# The VTK-free algorithm core: plain arrays, Eigen and CGAL. Linked into the VTK module and
# used directly by the core tests and benchmarks.
add_library(PointDetailCore STATIC
  BSplineLattice.cpp
  DetailExtraction.cpp
  DetailMapping.cpp
  MultilevelBSplineFit.cpp
  NeighborGraph.cpp
  NormalEstimation.cpp
  Parallel.cpp)
add_library(PointDetail::Core ALIAS PointDetailCore)
set_target_properties(PointDetailCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PointDetailCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PointDetailCore PUBLIC Eigen3::Eigen CGAL::CGAL Threads::Threads)
target_compile_options(PointDetailCore PRIVATE -Wall -Wextra)
