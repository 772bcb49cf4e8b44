# The VTK-free algorithm core: plain arrays, Eigen and CGAL. A shared library: the VTK module,
# the tests and the benchmarks all link the one copy.
add_library(PointDetailCore SHARED
  BlendingFunction.cpp
  BSplineLattice.cpp
  CoincidentPoints.cpp
  DetailExtraction.cpp
  DetailMapping.cpp
  DetailMixing.cpp
  DetailResampling.cpp
  DetailTransfer.cpp
  DirectFFD.cpp
  FaceOrientation.cpp
  HandleStretch.cpp
  HandleTwist.cpp
  HierarchicalEdit.cpp
  MultilevelBSplineFit.cpp
  NeighborGraph.cpp
  Parallel.cpp
  ParameterDomainInterpolator.cpp
  ParameterWarp.cpp
  PatchPaste.cpp
  ProcessGroup.cpp
  ReferencePlane.cpp
  SlabPartition.cpp
  StrokeSculpt.cpp
  TransferSupport.cpp
  # stage 1: a disk-like patch with an ordered boundary loop
  Selection/AdvancingFront.cpp
  Selection/BoundaryLoop.cpp
  Selection/BoundaryLoopReconstruction.cpp
  Selection/BoundaryLoopRefinement.cpp
  Selection/BoundaryLoopRepair.cpp
  Selection/DelaunayFacets.cpp
  Selection/DiskLikeness.cpp
  Selection/FaceBoundaryLoop.cpp
  Selection/FaceHoles.cpp
  Selection/GeodesicDistance.cpp
  Selection/GeodesicPatchSelection.cpp
  Selection/LoopContainment.cpp
  Selection/LoopNotches.cpp
  Selection/PatchGraph.cpp
  Selection/PatchMembership.cpp
  Selection/PatchNeighbourhood.cpp
  Selection/PatchNormals.cpp
  Selection/PatchPlanarMap.cpp
  Selection/PatchSelectionInput.cpp
  Selection/RimDetection.cpp
  Selection/SurfaceReconstruction.cpp
  Selection/TangentFrame.cpp
  # stage 2: the patch onto a rectangle
  Parameterization/ConvexEmbedding.cpp
  Parameterization/FaceParameterization.cpp
  Parameterization/FoldOverCount.cpp
  Parameterization/LocalDelaunayGraph.cpp
  Parameterization/LocalRetriangulation.cpp
  Parameterization/MeshlessParameterization.cpp
  Parameterization/NormalEstimation.cpp
  Parameterization/ParameterUntangling.cpp
  Parameterization/PointSimplification.cpp
  Parameterization/RectangleBoundaryMap.cpp
  Parameterization/SurfaceEdgeFlips.cpp)
add_library(PointDetail::Core ALIAS PointDetailCore)
set_target_properties(PointDetailCore PROPERTIES VERSION "${PROJECT_VERSION}" SOVERSION "${PROJECT_VERSION_MAJOR}")
# in the build tree only: the core headers are not installed
target_include_directories(PointDetailCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Selection>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Parameterization>")
target_link_libraries(PointDetailCore PUBLIC Eigen3::Eigen CGAL::CGAL Threads::Threads)
target_compile_options(PointDetailCore PRIVATE -Wall -Wextra)
# in the export set of the VTK module, which links it
install(TARGETS PointDetailCore EXPORT PointDetail LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
