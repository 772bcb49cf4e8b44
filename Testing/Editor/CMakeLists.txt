# The editor's tests: QTest driving the real widgets, under a private Xvfb.
find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(PointDetailEditorTests TestEditor.cxx)
set_target_properties(PointDetailEditorTests PROPERTIES AUTOMOC ON)
target_link_libraries(PointDetailEditorTests PRIVATE PointDetailEditor Qt5::Test)
vtk_module_autoinit(TARGETS PointDetailEditorTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
set(_shots "${CMAKE_CURRENT_BINARY_DIR}/screenshots")
file(MAKE_DIRECTORY "${_shots}")
add_test(NAME editor.widgets COMMAND PointDetailEditorTests)
set_tests_properties(editor.widgets PROPERTIES ENVIRONMENT
  "POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR};POINTDETAIL_SCREENSHOT_DIR=${_shots};DISPLAY=;QT_QPA_PLATFORM=xcb")

# the parts of the editor without a window
add_executable(PointDetailEditorPartsTests TestEditHistory.cxx TestEditorScans.cxx)
target_link_libraries(PointDetailEditorPartsTests PRIVATE PointDetailEditor GTest::gtest_main)
gtest_discover_tests(PointDetailEditorPartsTests TEST_PREFIX "editor." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR}")
