# One server-manager XML per reader or filter, in xml/; the glob keeps this list from
# being a merge point. XML_DOCUMENTATION needs Qt's help tools, absent without Qt dev files.
file(GLOB shellmaps_xmls CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/xml/*.xml")
paraview_add_plugin(ShellMaps
  VERSION "${PROJECT_VERSION}"
  MODULES ShellMaps::Readers ShellMaps::Filters
  SERVER_MANAGER_XML ${shellmaps_xmls}
  XML_DOCUMENTATION OFF)
