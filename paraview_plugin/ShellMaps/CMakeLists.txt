# One server-manager XML per reader or filter, in xml/; the glob keeps this list from
# being a merge point. The filters' help pages (Help button, ParaView's help) are built
# from the XMLs' <Documentation> when Qt's help tools are installed (Debian: qttools5-dev,
# qtxmlpatterns5-dev-tools; scripts/packages.txt); without them the panel's tooltips remain.
file(GLOB shellmaps_xmls CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/xml/*.xml")
find_program(SHELLMAPS_XMLPATTERNS NAMES xmlpatterns-qt5 xmlpatterns)
find_package(Qt5 QUIET COMPONENTS Help)
if (SHELLMAPS_XMLPATTERNS AND TARGET Qt5::qhelpgenerator)
  set(shellmaps_xml_documentation ON)
else ()
  set(shellmaps_xml_documentation OFF)
  message(STATUS "ShellMaps plugin: no help pages (xmlpatterns or Qt5 qhelpgenerator missing)")
endif ()
paraview_add_plugin(ShellMaps
  VERSION "${PROJECT_VERSION}"
  MODULES ShellMaps::Readers ShellMaps::Filters
  SERVER_MANAGER_XML ${shellmaps_xmls}
  XML_DOCUMENTATION ${shellmaps_xml_documentation}
  UI_RESOURCES icons/ShellMapsIcons.qrc)  # the filters' menu icons (ShowInMenu icon=":/ShellMaps/...")
