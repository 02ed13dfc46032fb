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
# Default colour maps for the filters' arrays (settings/ShellMapsSettings.json), added to ParaView's
# settings when the plugin loads: the JSON becomes a string constant of ShellMapsDefaultSettings.cxx.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/settings/ShellMapsSettings.json" shellmaps_settings_json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/settings/ShellMapsSettings.json")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ShellMapsSettingsJson.h"
  CONTENT "// Generated from settings/ShellMapsSettings.json by CMake.\nstatic const char* const shellmaps_settings_json = R\"json(${shellmaps_settings_json})json\";\n")
paraview_add_plugin(ShellMaps
  VERSION "${PROJECT_VERSION}"
  MODULES ShellMaps::Readers ShellMaps::Filters
  SOURCES settings/ShellMapsDefaultSettings.cxx
  SERVER_MANAGER_XML ${shellmaps_xmls}
  XML_DOCUMENTATION ${shellmaps_xml_documentation}
  UI_RESOURCES icons/ShellMapsIcons.qrc)  # the filters' menu icons (ShowInMenu icon=":/ShellMaps/...")
if (shellmaps_xml_documentation)  # ParaView 5.11's help rules do not depend on the XMLs they read
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/ShellMaps_doc.xslt" APPEND DEPENDS ${shellmaps_xmls})
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/ShellMaps.qch" APPEND
    DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/ShellMaps_doc.xslt")
endif ()
target_include_directories(ShellMaps PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(ShellMaps PRIVATE ParaView::RemotingServerManager)
