# The patch survey: random patches over CGAL's sample meshes (package libcgal-demo), the models
# of ../shared/data and analytic samplings, judged by ground truth. The full survey is run by
# hand (build/bin/PointDetailPatchSurvey); ctest runs a small slice.
find_package(CLI11 REQUIRED)

set(_meshes "${POINTDETAIL_CGAL_DATA_DIR}/data/meshes")
if(EXISTS "${POINTDETAIL_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${_meshes}/survey.stamp")
  file(ARCHIVE_EXTRACT INPUT "${POINTDETAIL_CGAL_DATA_ARCHIVE}" DESTINATION "${POINTDETAIL_CGAL_DATA_DIR}"
    PATTERNS "data/meshes/*.off")
  file(TOUCH "${_meshes}/survey.stamp")
endif()

add_executable(PointDetailPatchSurvey
  PatchSurvey.cxx
  PatchTrial.cxx
  SurveyCorpus.cxx
  SurveyGroundTruth.cxx
  SurveyReport.cxx)
target_link_libraries(PointDetailPatchSurvey PRIVATE PointDetail::Filters PointDetail::Core PointDetailSupport
  PointDetailTestingCommon CLI11::CLI11 VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_compile_definitions(PointDetailPatchSurvey PRIVATE "POINTDETAIL_SURVEY_CGAL_MESHES=\"${_meshes}\"")
target_compile_options(PointDetailPatchSurvey PRIVATE -Wall -Wextra)

# the survey's judge on meshes whose answers are known
add_executable(PointDetailSurveyTests TestSurveyGroundTruth.cxx SurveyGroundTruth.cxx)
target_link_libraries(PointDetailSurveyTests PRIVATE PointDetail::Core GTest::gtest_main)
gtest_discover_tests(PointDetailSurveyTests TEST_PREFIX "survey." DISCOVERY_TIMEOUT 60)

# the small slice, held to the targets that hold today: the meshes' (disks accepted, folding
# nothing) and every cloud patch the same with its points shuffled; the point clouds', the
# analytic samplings' and the own fold count's are printed
add_test(NAME survey.slice.meshes COMMAND PointDetailPatchSurvey --slice --no-analytic --shuffle --check meshes)
