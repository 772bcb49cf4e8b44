# pointdetail-editor, the Qt application: the document (the detail pipeline and the undo
# stack, no GUI) and the window (render view, handle widgets, tool panel) in a library that the
# tests drive too.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
add_library(PointDetailEditor STATIC
  EditHistory.h
  DocumentPoints.h
  EditorDocument.cxx
  EditorDocument.h
  EditorDocumentEdits.cxx
  EditorDocumentTwoModels.cxx
  EditorWindow.cxx
  EditorWindow.h
  EditorWindowTwoModels.cxx
  HandleWidgets.cxx
  HandleWidgets.h
  ModelView.cxx
  ModelView.h
  PanelControls.h
  ToolPanel.cxx
  ToolPanel.h
  TwoModelPanel.cxx
  TwoModelPanel.h)
set_target_properties(PointDetailEditor PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(PointDetailEditor PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PointDetailEditor PUBLIC
  PointDetail::Filters PointDetail::Core PointDetailSupport Qt5::Widgets
  VTK::GUISupportQt VTK::InteractionWidgets VTK::InteractionStyle VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::IOImage VTK::RenderingCore)
vtk_module_autoinit(TARGETS PointDetailEditor
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

add_executable(pointdetail-editor main.cxx)
target_link_libraries(pointdetail-editor PRIVATE PointDetailEditor)
install(TARGETS pointdetail-editor RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
