# Application support tests: point set files and offscreen rendering (which starts its own Xvfb).
add_executable(PointDetailApplicationTests
  TestPointSetIO.cxx
  TestOffscreenRendering.cxx)
target_link_libraries(PointDetailApplicationTests PRIVATE
  PointDetailSupport PointDetailTestingCommon GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOGeometry
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
vtk_module_autoinit(TARGETS PointDetailApplicationTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
gtest_discover_tests(PointDetailApplicationTests TEST_PREFIX "application." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR}")
