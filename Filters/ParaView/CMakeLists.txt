# The ParaView plugin `PointDetail`: the already built PointDetail::Filters module plus its
# client-server wrapping and server-manager XML, installed beside ParaView's own plugins.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS pointdetail_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${pointdetail_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  TARGET PointDetail::ParaViewPlugins)
# paraview_plugin_build installs under the prefix only; ParaView looks beside its own plugins
install(TARGETS PointDetail LIBRARY DESTINATION "${POINTDETAIL_PLUGIN_INSTALL_DIR}")

# Plugin lists naming the plugin file: one for the build tree (tests), one installed.
set(PLUGIN_FILE "${POINTDETAIL_PLUGIN_BUILD_FILE}")
configure_file(pointdetail.plugins.xml.in "${POINTDETAIL_PLUGIN_BUILD_DIR}/pointdetail.plugins.xml" @ONLY)
set(PLUGIN_FILE "${POINTDETAIL_PLUGIN_INSTALL_FILE}")
configure_file(pointdetail.plugins.xml.in "${CMAKE_CURRENT_BINARY_DIR}/install/pointdetail.plugins.xml" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/pointdetail.plugins.xml"
  DESTINATION "${POINTDETAIL_PLUGIN_INSTALL_DIR}")
set(POINTDETAIL_PLUGIN_BUILD_CONFIG "${POINTDETAIL_PLUGIN_BUILD_DIR}/pointdetail.plugins.xml"
  CACHE INTERNAL "The build tree's plugin list, for tests")

# Every login shell: ParaView's own plugin list plus ours (Debian's ParaView finds no list by
# itself). A list of files separated by colons, as PV_PLUGIN_CONFIG_FILE takes.
set(POINTDETAIL_PLUGIN_CONFIG_FILES
  "${POINTDETAIL_PARAVIEW_LIBRARY_DIR}/${PARAVIEW_PLUGIN_SUBDIR}/paraview.plugins.xml:${POINTDETAIL_PLUGIN_INSTALL_DIR}/pointdetail.plugins.xml")
configure_file(pointdetail-profile.sh.in "${CMAKE_CURRENT_BINARY_DIR}/pointdetail.sh" @ONLY)
set(POINTDETAIL_PROFILE_DIR "/etc/profile.d" CACHE PATH "Where the login-shell profile script is installed")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/pointdetail.sh" DESTINATION "${POINTDETAIL_PROFILE_DIR}")
