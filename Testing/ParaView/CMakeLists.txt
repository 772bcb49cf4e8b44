# The plugin loaded in pvpython and every filter run through ParaView's proxies.
find_program(POINTDETAIL_PVPYTHON pvpython)
if(POINTDETAIL_PVPYTHON)
  add_test(NAME paraview.plugin
    COMMAND "${POINTDETAIL_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py" "${POINTDETAIL_PLUGIN_BUILD_FILE}")
  set_tests_properties(paraview.plugin PROPERTIES
    ENVIRONMENT "PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY};POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR};PV_PLUGIN_CONFIG_FILE=${POINTDETAIL_PLUGIN_BUILD_CONFIG}"
    TIMEOUT 300)
endif()
