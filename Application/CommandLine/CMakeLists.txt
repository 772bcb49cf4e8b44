# pointdetail, the command-line tool.
add_executable(pointdetail
  CommandLineArguments.cxx
  CommandSupport.cxx
  CommandTable.cxx
  ConciseOutputWindow.cxx
  EditCommands.cxx
  GalleryCommand.cxx
  LoopsCommand.cxx
  MainJob.cxx
  ModelHelpers.cxx
  StageCommands.cxx
  StageReporter.cxx
  TransplantCommand.cxx
  main.cxx)
target_link_libraries(pointdetail PRIVATE
  PointDetail::Filters PointDetailSupport VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel)
target_compile_definitions(pointdetail PRIVATE
  "POINTDETAIL_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/pointdetail/data\""
  "POINTDETAIL_BUILD_DATA_DIR=\"${POINTDETAIL_BUILD_DATA_DIR}\"")
install(TARGETS pointdetail RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
