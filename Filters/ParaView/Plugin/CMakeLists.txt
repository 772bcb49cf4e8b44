paraview_add_plugin(PointDetail
  VERSION "${PROJECT_VERSION}"
  MODULES PointDetail::Filters
  SERVER_MANAGER_XML PointDetail.xml)
