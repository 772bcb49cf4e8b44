# The VTK-free algorithm core: plain arrays, Eigen and CGAL. One folder per stage, each an object
# library that sees only its own headers and those of the stages below it (a dependency upward
# does not compile), all in one shared library: the VTK module, the tests and the benchmarks
# link the one copy.
function(pointdetail_core_stage stage)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "BELOW;SOURCES")
  list(TRANSFORM arg_SOURCES PREPEND "${stage}/")
  add_library(PointDetailCore${stage} OBJECT ${arg_SOURCES})
  set_target_properties(PointDetailCore${stage} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(PointDetailCore${stage} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/${stage}")
  foreach(lower IN LISTS arg_BELOW)
    target_link_libraries(PointDetailCore${stage} PUBLIC PointDetailCore${lower})
  endforeach()
  target_link_libraries(PointDetailCore${stage} PUBLIC Eigen3::Eigen CGAL::CGAL Threads::Threads)
  # no errno from sqrt and friends (the core reads none): a square root is then one instruction,
  # and a loop of them vectorizes (the detail mapping's normals); results are the same to the bit
  target_compile_options(PointDetailCore${stage} PRIVATE -Wall -Wextra -fno-math-errno)
endfunction()

# types, errors, progress, threads and process groups
pointdetail_core_stage(Common SOURCES
  LargeBuffer.cpp
  Parallel.cpp
  ProcessGroup.cpp
  SlabPartition.cpp)

# k-d tree, spatial hash, neighbour graph, normals, coincident points, reference plane, Delaunay
# triangulations, surface reconstruction
pointdetail_core_stage(Geometry BELOW Common SOURCES
  AdvancingFront.cpp
  CoincidentPoints.cpp
  DelaunayFacets.cpp
  FaceOrientation.cpp
  NeighborGraph.cpp
  NormalEstimation.cpp
  PointGrid.cpp
  ReferencePlane.cpp
  SurfaceReconstruction.cpp)

# the multilevel B-spline base surface: lattice, cubic basis, MBA fit, blending function,
# parameter-domain interpolation
pointdetail_core_stage(BaseSurface BELOW Geometry SOURCES
  BSplineLattice.cpp
  BlendingFunction.cpp
  LeastSquaresLevel.cpp
  MultilevelBSplineFit.cpp
  ParameterDomainInterpolator.cpp
  SpanMoments.cpp)

# stage 1: the disk-like patch around a seed and its boundary loop
pointdetail_core_stage(Selection BELOW Geometry SOURCES
  BoundaryLoop.cpp
  BoundaryLoopReconstruction.cpp
  BoundaryLoopRefinement.cpp
  BoundaryLoopRepair.cpp
  DiskLikeness.cpp
  FaceBoundaryLoop.cpp
  FaceHoles.cpp
  GeodesicDistance.cpp
  GeodesicPatchSelection.cpp
  LoopContainment.cpp
  LoopNotches.cpp
  PatchGraph.cpp
  PatchMembership.cpp
  PatchNeighborhood.cpp
  PatchNormals.cpp
  PatchPlanarMap.cpp
  PatchSelectionInput.cpp
  RimDetection.cpp
  TangentFrame.cpp)

# stage 2: the patch onto a rectangle
pointdetail_core_stage(Parameterization BELOW Geometry SOURCES
  ConvexEmbedding.cpp
  FaceParameterization.cpp
  FoldOverCount.cpp
  LocalDelaunayGraph.cpp
  LocalRetriangulation.cpp
  MeshlessParameterization.cpp
  ParameterUntangling.cpp
  PointSimplification.cpp
  RectangleBoundaryMap.cpp
  SurfaceEdgeFlips.cpp)

# stage 3: detail coordinates over the base surface, their mapping back, resampling
pointdetail_core_stage(Detail BELOW BaseSurface SOURCES
  DetailExtraction.cpp
  DetailMapping.cpp
  DetailResampling.cpp)

# stage 4: edits of the base surface (hierarchical edit, direct FFD, stretch, twist, sculpt)
pointdetail_core_stage(Editing BELOW BaseSurface SOURCES
  DirectFFD.cpp
  HandleStretch.cpp
  HandleTwist.cpp
  HierarchicalEdit.cpp
  StrokeSculpt.cpp)

# stage 5: detail transfer, mixing, parameter warps, cut-and-paste
pointdetail_core_stage(Transfer BELOW Detail SOURCES
  DetailBlending.cpp
  DetailMixing.cpp
  DetailTransfer.cpp
  ParameterWarp.cpp
  PastePlacement.cpp
  PatchPaste.cpp
  TransferSupport.cpp)

# scan files: LAS, E57, PCD, PLY, PTS, PTX, text columns, read into and written from a point table
pointdetail_core_stage(ScanFiles BELOW Common SOURCES
  BinaryFile.cpp
  E57Pages.cpp
  E57Prototype.cpp
  E57Reading.cpp
  E57Writing.cpp
  E57Xml.cpp
  LasPointLayout.cpp
  LasReading.cpp
  LasWriting.cpp
  ObjFile.cpp
  OffFile.cpp
  PcdReading.cpp
  PcdWriting.cpp
  PlyFile.cpp
  PointTable.cpp
  PtxFile.cpp
  ScanFile.cpp
  TextColumnsFile.cpp
  TextLines.cpp)
find_package(liblzf REQUIRED CONFIG)
find_package(EXPAT REQUIRED)
target_link_libraries(PointDetailCoreScanFiles PRIVATE liblzf::liblzf EXPAT::EXPAT)

set(stages Common Geometry BaseSurface Selection Parameterization Detail Editing Transfer ScanFiles)
set(objects)
set(folders)
foreach(stage IN LISTS stages)
  list(APPEND objects "$<TARGET_OBJECTS:PointDetailCore${stage}>")
  list(APPEND folders "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${stage}>")
endforeach()
# CGAL asks every file that sees it to be compiled with -frounding-math (its interval arithmetic
# switches the rounding mode), which keeps GCC from vectorizing square roots and from folding
# constants. The hot loops below never see CGAL, so they are compiled without it, and without
# trapping math (no code here reads the floating-point exception flags), under which GCC turns a
# choice between two values into a blend and vectorizes the loop; the values are IEEE's either
# way. A CGAL include in one of them fails the configuration rather than its predicates.
set(_without_rounding_math
  BaseSurface/BSplineLattice.cpp
  BaseSurface/LeastSquaresLevel.cpp
  BaseSurface/MultilevelBSplineFit.cpp
  BaseSurface/SpanMoments.cpp
  Detail/DetailExtraction.cpp
  Detail/DetailMapping.cpp)
foreach(source IN LISTS _without_rounding_math)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${source}" _text)
  if(_text MATCHES "#include [<\"](CGAL/|DelaunayTriangulation2)")
    message(FATAL_ERROR "${source} includes CGAL: it must be compiled with -frounding-math")
  endif()
  set_property(SOURCE "${source}" APPEND PROPERTY COMPILE_OPTIONS -fno-rounding-math -fno-trapping-math)
endforeach()

add_library(PointDetailCore SHARED ${objects})
add_library(PointDetail::Core ALIAS PointDetailCore)
set_target_properties(PointDetailCore PROPERTIES VERSION "${PROJECT_VERSION}" SOVERSION "${PROJECT_VERSION_MAJOR}")
# in the build tree only: the core headers are not installed
target_include_directories(PointDetailCore PUBLIC ${folders})
target_link_libraries(PointDetailCore PUBLIC Eigen3::Eigen CGAL::CGAL Threads::Threads PRIVATE liblzf::liblzf EXPAT::EXPAT)
# in the export set of the VTK module, which links it
install(TARGETS PointDetailCore EXPORT PointDetail LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
