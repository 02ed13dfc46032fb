# The ShellMaps ParaView plugin: declarations only (one server-manager XML per
# filter or reader); the logic lives in the ShellMaps::Readers / ShellMaps::Filters modules.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ShellMaps/paraview.plugin"
  PROVIDES_PLUGINS shellmaps_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${shellmaps_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS_FILE_NAME "shellmaps.plugins.xml"
  DISABLE_XML_DOCUMENTATION ON)
# Where the built plugin is, for tests and the README (PV_PLUGIN_PATH).
set(SHELLMAPS_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/ShellMaps" PARENT_SCOPE)
