# Support shared by the command-line tool and the editor: point set files by extension, and
# offscreen rendering to PNG (with a private Xvfb when there is no X server).
add_library(PointDetailSupport STATIC
  PointSetIO.cxx
  PointSetIO.h
  OffscreenRendering.cxx
  OffscreenRendering.h)
# static, but linked into the editor's and the Python-side shared objects later
set_target_properties(PointDetailSupport PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PointDetailSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# the X connection check before VTK opens a window (VTK aborts when it cannot)
find_package(X11 REQUIRED)
target_link_libraries(PointDetailSupport
  PUBLIC
    VTK::CommonCore VTK::CommonDataModel
  PRIVATE
    VTK::CommonExecutionModel VTK::FiltersCore VTK::IOCore VTK::IOPLY VTK::IOGeometry VTK::IOXML
    VTK::IOImage VTK::RenderingCore X11::X11
  # executables that render must link these themselves (TOOLCHAIN.md); public so they do
  PUBLIC
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
# registers the OpenGL render window, mappers and interactor style with VTK's factories
vtk_module_autoinit(TARGETS PointDetailSupport
  MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
