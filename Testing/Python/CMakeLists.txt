# The pipelines again from Python (VTK's wrapping), with pytest and Debian's /usr/bin/python3,
# against the build tree.
set(POINTDETAIL_TEST_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python that imports ParaView's vtkmodules")
set(_pythonpath "${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..")
add_test(NAME python.pipeline
  COMMAND "${POINTDETAIL_TEST_PYTHON}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(python.pipeline PROPERTIES
  ENVIRONMENT "PYTHONPATH=${_pythonpath};LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY};POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
