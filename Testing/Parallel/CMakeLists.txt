# The filters with their input split over MPI ranks: `mpirun -np N pvbatch --symmetric` runs a
# script on every rank, which compares the distributed result with the serial one (2 and 4
# ranks; oversubscribed on a small machine). OpenMPI refuses root without --allow-run-as-root.
find_program(POINTDETAIL_PVBATCH pvbatch)
if(NOT POINTDETAIL_PVBATCH OR NOT MPIEXEC_EXECUTABLE)
  message(STATUS "PointDetail: no pvbatch or mpiexec, the distributed tests are left out")
  return()
endif()
# (not on one rank: the filters then run serially, and the comparison with the serial run would
# compare them with themselves; the refusals also on one rank: a broken piece file there too)
foreach(_script pipeline editing redistribution refusals)
  set(_counts 2 4)
  if(_script STREQUAL "refusals")
    set(_counts 1 2 4)
  endif()
  foreach(_ranks IN LISTS _counts)
    add_test(NAME parallel.${_script}.ranks${_ranks}
      COMMAND "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${_ranks}
        "${POINTDETAIL_PVBATCH}" --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/distributed_${_script}.py")
    set_tests_properties(parallel.${_script}.ranks${_ranks} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY};POINTDETAIL_SHARED_DATA_DIR=${POINTDETAIL_SHARED_DATA_DIR}"
      TIMEOUT 300)
  endforeach()
endforeach()

# meshes split by their cells (points on the borders on two ranks) through paraview.simple
foreach(_ranks 2 4)
  add_test(NAME parallel.mesh.ranks${_ranks}
    COMMAND "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${_ranks}
      "${POINTDETAIL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/distributed_mesh.py" "${POINTDETAIL_PLUGIN_BUILD_FILE}"
      "${POINTDETAIL_SHARED_DATA_DIR}")
  set_tests_properties(parallel.mesh.ranks${_ranks} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
    TIMEOUT 300)
endforeach()

# ParaView's client on a pvserver of two ranks, the plugin on both sides
find_program(POINTDETAIL_PVSERVER pvserver)
find_program(POINTDETAIL_PVPYTHON pvpython)
if(POINTDETAIL_PVSERVER AND POINTDETAIL_PVPYTHON)
  add_test(NAME parallel.client_server
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh" "${MPIEXEC_EXECUTABLE}" "${POINTDETAIL_PVSERVER}"
      "${POINTDETAIL_PVPYTHON}" "${POINTDETAIL_PLUGIN_BUILD_FILE}" 2)
  set_tests_properties(parallel.client_server PROPERTIES
    ENVIRONMENT "PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
    TIMEOUT 300)
endif()

# the README's pvbatch recipe as printed, on 1, 2 and 4 ranks
add_test(NAME parallel.readme_recipe
  COMMAND "${POINTDETAIL_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/readme_recipe.py" "${MPIEXEC_EXECUTABLE}"
    "${POINTDETAIL_PVBATCH}" "${POINTDETAIL_SHARED_DATA_DIR}/..")
set_tests_properties(parallel.readme_recipe PROPERTIES
  ENVIRONMENT "PYTHONPATH=${POINTDETAIL_PYTHON_BUILD_PACKAGE}/..;LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY};PV_PLUGIN_CONFIG_FILE=${POINTDETAIL_PARAVIEW_LIBRARY_DIR}/${PARAVIEW_PLUGIN_SUBDIR}/paraview.plugins.xml:${POINTDETAIL_PLUGIN_BUILD_CONFIG}"
  TIMEOUT 900)
