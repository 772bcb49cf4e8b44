# Application support tests: point set files and offscreen rendering (which starts its own Xvfb).
add_executable(PointDetailApplicationTests
  TestModelRecomposition.cxx
  TestPatchWriteBack.cxx
  TestPointSetIO.cxx
  TestOffscreenRendering.cxx
  TestVtkMessageCapture.cxx)
target_link_libraries(PointDetailApplicationTests PRIVATE
  PointDetailSupport PointDetailTestingCommon GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::IOGeometry
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
vtk_module_autoinit(TARGETS PointDetailApplicationTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
gtest_discover_tests(PointDetailApplicationTests TEST_PREFIX "application." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR}")

# the command-line tool, run as a user would (pytest drives it)
if(TARGET pointdetail)
  add_test(NAME application.command_line
    COMMAND "${POINTDETAIL_TEST_PYTHON}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_command_line.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(application.command_line PROPERTIES TIMEOUT 900
    ENVIRONMENT "POINTDETAIL_TOOL=$<TARGET_FILE:pointdetail>;PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY};POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# every command the README prints, run as printed from a checkout-like directory (pytest drives
# them): `pointdetail` is the build tree's, found on PATH as a reader's shell finds the installed one
if(TARGET pointdetail)
  add_test(NAME application.readme_commands
    COMMAND "${POINTDETAIL_TEST_PYTHON}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/test_readme_commands.py"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(application.readme_commands PROPERTIES TIMEOUT 600
    ENVIRONMENT "PATH=$<TARGET_FILE_DIR:pointdetail>:$ENV{PATH};POINTDETAIL_TOOL=$<TARGET_FILE:pointdetail>;PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY};POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
