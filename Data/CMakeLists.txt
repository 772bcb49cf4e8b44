# Models the tools use by default and the tests read, taken from the Debian package
# libcgal-demo (CGAL's sample data) at configure time: nothing large lives in the repository.
set(POINTDETAIL_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
  CACHE FILEPATH "CGAL's sample data (package libcgal-demo)")
set(POINTDETAIL_BUILD_DATA_DIR "${CMAKE_BINARY_DIR}/share/pointdetail/data" CACHE INTERNAL "")
set(_models
  data/meshes/bunny00.off
  data/meshes/elephant.off
  data/meshes/head.off
  data/points_3/kitten.xyz)
set(_unpacked "${CMAKE_BINARY_DIR}/cgal-data")
if(EXISTS "${POINTDETAIL_CGAL_DATA_ARCHIVE}")
  if(NOT EXISTS "${_unpacked}/data/meshes/bunny00.off")
    file(ARCHIVE_EXTRACT INPUT "${POINTDETAIL_CGAL_DATA_ARCHIVE}" DESTINATION "${_unpacked}" PATTERNS ${_models})
  endif()
  foreach(model IN LISTS _models)
    get_filename_component(name "${model}" NAME)
    configure_file("${_unpacked}/${model}" "${POINTDETAIL_BUILD_DATA_DIR}/${name}" COPYONLY)
    install(FILES "${_unpacked}/${model}" DESTINATION "${CMAKE_INSTALL_DATADIR}/pointdetail/data")
  endforeach()
else()
  message(WARNING "PointDetail: ${POINTDETAIL_CGAL_DATA_ARCHIVE} is missing (install libcgal-demo): "
    "`pointdetail run` will need --input, and the tests on CGAL's models will fail")
endif()
