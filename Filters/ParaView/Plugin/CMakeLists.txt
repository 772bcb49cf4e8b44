paraview_add_plugin(PointDetail
  REQUIRED_ON_SERVER REQUIRED_ON_CLIENT # both sides of a client connected to a pvserver load it
  VERSION "${PROJECT_VERSION}"
  MODULES PointDetail::Filters
  SERVER_MANAGER_XML PointDetail.xml)
