# Support shared by the command-line tool and the editor: point set files by extension, and
# offscreen rendering to PNG (with a private Xvfb when there is no X server).
#
# The public API of the point set files is PointSetIO.h; the other headers listed with it are its
# private parts (namespace pointdetail::io::detail), one topic a file.
add_library(PointDetailSupport STATIC
  PointSetIO.cxx
  PointSetIO.h
  SafeFileReplacement.cxx
  # the formats
  PlyFormat.cxx
  PlyFormat.h
  ObjFormat.cxx
  ObjFormat.h
  OffFormat.cxx
  OffFormat.h
  ScanFormat.cxx
  ScanFormat.h
  VtpFormat.cxx
  VtpFormat.h
  # checks of the files before VTK's readers see them, and of the data read and to be written
  PlyFileCheck.cxx
  PlyFileCheck.h
  ObjFileCheck.cxx
  ObjFileCheck.h
  ObjVertexRestoration.cxx
  ObjVertexRestoration.h
  PointSetChecks.cxx
  PointSetChecks.h
  # VTK's readers and writers, and the arrays they take
  VtkReaderWriter.h
  PointArrays.cxx
  PointArrays.h
  # text and files
  TextParsing.cxx
  TextParsing.h
  WholeFileReading.cxx
  WholeFileReading.h
  TextFileWriting.cxx
  TextFileWriting.h
  FileNames.cxx
  FileNames.h
  # an edited patch back into its model, a model whose points changed recomposed
  PatchWriteBack.cxx
  PatchWriteBack.h
  ModelRecomposition.cxx
  ModelRecomposition.h
  # offscreen rendering
  OffscreenRendering.cxx
  OffscreenRendering.h
  XDisplay.cxx
  XDisplay.h)
# what VTK's objects say, caught: for the support, the editor and the tests alike (the filter
# tests link it alone)
add_library(PointDetailVtkMessages STATIC VtkMessageCapture.cxx VtkMessageCapture.h)
set_target_properties(PointDetailVtkMessages PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PointDetailVtkMessages PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PointDetailVtkMessages PUBLIC VTK::CommonCore PRIVATE VTK::CommonExecutionModel)

# static, but linked into the editor's and the Python-side shared objects later
set_target_properties(PointDetailSupport PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(PointDetailSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# the X connection check before VTK opens a window (VTK aborts when it cannot)
find_package(X11 REQUIRED)
target_link_libraries(PointDetailSupport
  PUBLIC
    VTK::CommonCore VTK::CommonDataModel PointDetailVtkMessages
  PRIVATE
    PointDetail::Filters PointDetail::Core
    VTK::CommonExecutionModel VTK::FiltersCore VTK::IOCore VTK::IOPLY VTK::IOGeometry VTK::IOXML
    VTK::IOImage VTK::RenderingCore X11::X11
  # executables that render must link these themselves (TOOLCHAIN.md); public so they do
  PUBLIC
    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
# registers the OpenGL render window, mappers and interactor style with VTK's factories
vtk_module_autoinit(TARGETS PointDetailSupport
  MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
