add_executable(PointDetailCoreTests
  TestBlendingFunction.cpp
  TestBoundaryLoopRepair.cpp
  TestBSplineLattice.cpp
  TestDetailCoordinates.cpp
  TestDetailMixing.cpp
  TestDetailResampling.cpp
  TestDetailTransfer.cpp
  TestDirectFFD.cpp
  TestFaceBoundaryLoop.cpp
  TestGeodesicPatchSelection.cpp
  TestHandleStretch.cpp
  TestHandleTwist.cpp
  TestHierarchicalEdit.cpp
  TestKdTree.cpp
  TestMeshlessParameterization.cpp
  TestParameterUntangling.cpp
  TestMultilevelBSplineFit.cpp
  TestPatchPaste.cpp
  TestSlabPartition.cpp
  TestStrokeSculpt.cpp
  TestSurfaceReconstruction.cpp)
target_link_libraries(PointDetailCoreTests PRIVATE PointDetail::Core PointDetailTestingCommon GTest::gtest_main)
gtest_discover_tests(PointDetailCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
