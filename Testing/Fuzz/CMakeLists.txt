# Fuzz targets for every reader: the point set and scan formats (through io::ReadPointSet), a VTP file as
# the stages take it (vtkGeometricDetailMapping on its arrays and lattice), and the parallel
# summary file (vtkPointDetailXMLPPolyDataReader).
#
# With POINTDETAIL_BUILD_FUZZERS (clang) each is a libFuzzer program: run_fuzzers.py builds and
# runs them. Otherwise each is built with a main that replays files, and ctest replays the seeds
# and every crashing input found (regressions/) through it.

# name, corpus folder, source, and the extension a point set target reads
set(_pointdetail_fuzz_targets
  "FuzzPlyFile ply FuzzPointSetFile.cxx .ply"
  "FuzzObjFile obj FuzzPointSetFile.cxx .obj"
  "FuzzOffFile off FuzzPointSetFile.cxx .off"
  "FuzzXyzFile xyz FuzzPointSetFile.cxx .xyz"
  "FuzzVtpFile vtp FuzzPointSetFile.cxx .vtp"
  "FuzzStageInputs stage FuzzStageInputs.cxx"
  "FuzzParallelSummaryFile pvtp FuzzParallelSummaryFile.cxx"
  "FuzzLasFile las FuzzPointSetFile.cxx .las"
  "FuzzE57File e57 FuzzPointSetFile.cxx .e57"
  "FuzzPcdFile pcd FuzzPointSetFile.cxx .pcd"
  "FuzzPtsFile pts FuzzPointSetFile.cxx .pts"
  "FuzzPtxFile ptx FuzzPointSetFile.cxx .ptx"
  "FuzzCsvFile csv FuzzPointSetFile.cxx .csv"
  "FuzzPlyBulkFile plybulk FuzzScanFile.cxx .ply"
  "FuzzObjBulkFile objbulk FuzzScanFile.cxx .obj"
  "FuzzOffBulkFile offbulk FuzzScanFile.cxx .off")

foreach(_entry IN LISTS _pointdetail_fuzz_targets)
  separate_arguments(_fields UNIX_COMMAND "${_entry}")
  list(GET _fields 0 _target)
  list(GET _fields 1 _corpus)
  list(GET _fields 2 _source)
  if(POINTDETAIL_BUILD_FUZZERS)
    add_executable(${_target} ${_source} FuzzInputFile.h)
    target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${_target} ${_source} FuzzInputFile.h ReplayInputs.cxx)
  endif()
  list(LENGTH _fields _count)
  if(_count GREATER 3)
    list(GET _fields 3 _extension)
    target_compile_definitions(${_target} PRIVATE "POINTDETAIL_FUZZ_EXTENSION=\"${_extension}\"")
  endif()
  target_link_libraries(${_target} PRIVATE
    PointDetailSupport PointDetailVtkMessages PointDetail::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

  if(NOT POINTDETAIL_BUILD_FUZZERS AND POINTDETAIL_BUILD_TESTING)
    set(_inputs "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${_corpus}")
    if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_corpus}")
      list(APPEND _inputs "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_corpus}")
    endif()
    add_test(NAME fuzz.replay.${_corpus} COMMAND ${_target} ${_inputs})
    set_tests_properties(fuzz.replay.${_corpus} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
