add_executable(PointDetailCoreTests
  TestBSplineLattice.cpp
  TestDetailCoordinates.cpp
  TestKdTree.cpp
  TestMultilevelBSplineFit.cpp)
target_link_libraries(PointDetailCoreTests PRIVATE PointDetail::Core PointDetailTestingCommon GTest::gtest_main)
gtest_discover_tests(PointDetailCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
