# pointdetail, the command-line tool.
add_executable(pointdetail
  CommandOptions.cxx
  CommandSupport.cxx
  CommandTable.cxx
  ConciseOutputWindow.cxx
  EditCommands.cxx
  GalleryCommand.cxx
  LoopsCommand.cxx
  MainJob.cxx
  ModelHelpers.cxx
  ModelJobOptions.cxx
  StageCommands.cxx
  StageReporter.cxx
  TransplantCommand.cxx
  main.cxx)
target_link_libraries(pointdetail PRIVATE
  PointDetail::Filters PointDetail::Core PointDetailSupport VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel)
# the options, parsed and documented (Debian's libcli11-dev, header-only)
find_package(CLI11 REQUIRED CONFIG)
target_link_libraries(pointdetail PRIVATE CLI11::CLI11)
target_compile_definitions(pointdetail PRIVATE
  "POINTDETAIL_VERSION=\"${PROJECT_VERSION}\""
  "POINTDETAIL_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/pointdetail/data\""
  "POINTDETAIL_BUILD_DATA_DIR=\"${POINTDETAIL_BUILD_DATA_DIR}\"")
install(TARGETS pointdetail RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
