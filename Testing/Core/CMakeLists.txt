add_executable(PointDetailCoreTests
  TestBSplineLattice.cpp
  TestBlendingFunction.cpp
  TestDetailCoordinates.cpp
  TestDetailMixing.cpp
  TestDetailResampling.cpp
  TestDetailTransfer.cpp
  TestDirectFFD.cpp
  TestFaceOrientation.cpp
  TestHandleStretch.cpp
  TestHandleTwist.cpp
  TestHierarchicalEdit.cpp
  TestKdTree.cpp
  TestMultilevelBSplineFit.cpp
  TestPatchPaste.cpp
  TestSlabPartition.cpp
  TestStrokeSculpt.cpp
  Parameterization/TestFaceParameterization.cpp
  Parameterization/TestMeshlessParameterization.cpp
  Parameterization/TestParameterUntangling.cpp
  Selection/TestBoundaryLoopRepair.cpp
  Selection/TestFaceBoundaryLoop.cpp
  Selection/TestGeodesicPatchSelection.cpp
  Selection/TestLoopNotches.cpp
  Selection/TestSurfaceReconstruction.cpp)
target_link_libraries(PointDetailCoreTests PRIVATE PointDetail::Core PointDetailTestingCommon GTest::gtest_main)
gtest_discover_tests(PointDetailCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
