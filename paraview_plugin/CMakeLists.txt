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
  DISABLE_XML_DOCUMENTATION OFF)  # ShellMaps/CMakeLists.txt decides (Qt's help tools present)
# Where the built plugin is, for tests and the README (PV_PLUGIN_PATH).
set(SHELLMAPS_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/ShellMaps" PARENT_SCOPE)

# Examples (one pvpython script per filter, each saving its pipeline as a .pvsm state) and the
# sample data they open, made by the build with `shellmap make-mesh`, beside the plugin in
# the build tree and in the installed tree.
set(shellmaps_plugin_out "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/ShellMaps")
file(GLOB shellmaps_examples CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ShellMaps/examples/*.py")
set(shellmaps_example_outputs)
foreach(example IN LISTS shellmaps_examples)
  get_filename_component(name "${example}" NAME)
  add_custom_command(OUTPUT "${shellmaps_plugin_out}/examples/${name}"
    COMMAND ${CMAKE_COMMAND} -E copy "${example}" "${shellmaps_plugin_out}/examples/${name}"
    DEPENDS "${example}")
  list(APPEND shellmaps_example_outputs "${shellmaps_plugin_out}/examples/${name}")
endforeach()
foreach(mesh IN ITEMS bumpy-sphere tile-weave)
  add_custom_command(OUTPUT "${shellmaps_plugin_out}/data/${mesh}.obj"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${shellmaps_plugin_out}/data"
    COMMAND $<TARGET_FILE:shellmap> make-mesh ${mesh} -o "${shellmaps_plugin_out}/data/${mesh}.obj"
    DEPENDS shellmap
    COMMENT "Sample data for the plugin's examples: ${mesh}.obj")
  list(APPEND shellmaps_example_outputs "${shellmaps_plugin_out}/data/${mesh}.obj")
endforeach()
# Example states (File > Load State): each example run once by the build, in one pvpython process.
find_program(SHELLMAPS_PVPYTHON pvpython)
if (SHELLMAPS_PVPYTHON)
  set(shellmaps_states)
  foreach(example IN LISTS shellmaps_examples)
    get_filename_component(name "${example}" NAME_WE)
    if (NOT name STREQUAL "sample")
      list(APPEND shellmaps_states "${shellmaps_plugin_out}/states/${name}.pvsm")
    endif ()
  endforeach()
  add_custom_command(OUTPUT ${shellmaps_states}
    COMMAND ${SHELLMAPS_PVPYTHON} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/ShellMaps/make_states.py"
      "${shellmaps_plugin_out}/examples" "${shellmaps_plugin_out}/states"
    DEPENDS ShellMaps ${shellmaps_example_outputs} "${CMAKE_CURRENT_SOURCE_DIR}/ShellMaps/make_states.py"
    COMMENT "Example ParaView states of the plugin (states/*.pvsm)")
  list(APPEND shellmaps_example_outputs ${shellmaps_states})
else ()
  message(STATUS "ShellMaps plugin: no pvpython, no example states")
endif ()
add_custom_target(ShellMaps_examples ALL DEPENDS ${shellmaps_example_outputs})
install(DIRECTORY "${shellmaps_plugin_out}/examples" "${shellmaps_plugin_out}/data" "${shellmaps_plugin_out}/states"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/ShellMaps" OPTIONAL)
