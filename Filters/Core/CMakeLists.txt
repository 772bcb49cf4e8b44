# The VTK-free algorithm core: plain arrays, Eigen and CGAL. A shared library: the VTK module,
# the tests and the benchmarks all link the one copy.
add_library(PointDetailCore SHARED
  BlendingFunction.cpp
  BoundaryLoop.cpp
  BoundaryLoopReconstruction.cpp
  BoundaryLoopRefinement.cpp
  BoundaryLoopRepair.cpp
  BSplineLattice.cpp
  CoincidentPoints.cpp
  ConvexEmbedding.cpp
  DetailExtraction.cpp
  DetailMapping.cpp
  DetailMixing.cpp
  DetailResampling.cpp
  DetailTransfer.cpp
  DirectFFD.cpp
  DiskLikeness.cpp
  FaceBoundaryLoop.cpp
  FoldOverCount.cpp
  GeodesicDistance.cpp
  GeodesicPatchSelection.cpp
  HandleStretch.cpp
  HandleTwist.cpp
  HierarchicalEdit.cpp
  LocalDelaunayGraph.cpp
  ParameterUntangling.cpp
  MeshlessParameterization.cpp
  MultilevelBSplineFit.cpp
  NeighborGraph.cpp
  NormalEstimation.cpp
  Parallel.cpp
  ParameterDomainInterpolator.cpp
  ParameterWarp.cpp
  PatchGraph.cpp
  PatchMembership.cpp
  PatchNeighbourhood.cpp
  PatchNormals.cpp
  PatchPaste.cpp
  PatchPlanarMap.cpp
  PatchSelectionInput.cpp
  PointSimplification.cpp
  ProcessGroup.cpp
  RectangleBoundaryMap.cpp
  ReferencePlane.cpp
  RimDetection.cpp
  SlabPartition.cpp
  StrokeSculpt.cpp
  SurfaceReconstruction.cpp
  TangentFrame.cpp
  TransferSupport.cpp)
add_library(PointDetail::Core ALIAS PointDetailCore)
set_target_properties(PointDetailCore PROPERTIES VERSION "${PROJECT_VERSION}" SOVERSION "${PROJECT_VERSION_MAJOR}")
# in the build tree only: the core headers are not installed
target_include_directories(PointDetailCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(PointDetailCore PUBLIC Eigen3::Eigen CGAL::CGAL Threads::Threads)
target_compile_options(PointDetailCore PRIVATE -Wall -Wextra)
# in the export set of the VTK module, which links it
install(TARGETS PointDetailCore EXPORT PointDetail LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
