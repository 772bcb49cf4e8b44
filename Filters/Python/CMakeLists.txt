# VTK's own Python wrapping of PointDetail::Filters, as the package `pointdetail`.
set(POINTDETAIL_PYTHON_DESTINATION
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the pointdetail Python package is installed, relative to the prefix")

vtk_module_wrap_python(
  MODULES ${pointdetail_modules}
  PYTHON_PACKAGE pointdetail
  MODULE_DESTINATION "${POINTDETAIL_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  TARGET PointDetail::Python)

# The package's __init__.py knows where the plugin is: the build tree's copy points at the
# plugin in the build tree, the installed one at the installed plugin.
set(POINTDETAIL_PYTHON_BUILD_PACKAGE "${CMAKE_BINARY_DIR}/${POINTDETAIL_PYTHON_DESTINATION}/pointdetail"
  CACHE INTERNAL "")
set(PLUGIN_FILE "${POINTDETAIL_PLUGIN_BUILD_FILE}")
configure_file(__init__.py.in "${POINTDETAIL_PYTHON_BUILD_PACKAGE}/__init__.py" @ONLY)
set(PLUGIN_FILE "${POINTDETAIL_PLUGIN_INSTALL_FILE}")
configure_file(__init__.py.in "${CMAKE_CURRENT_BINARY_DIR}/install/__init__.py" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/__init__.py"
  DESTINATION "${POINTDETAIL_PYTHON_DESTINATION}/pointdetail")
