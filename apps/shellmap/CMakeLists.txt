# The `shellmap` CLI: one file per subcommand (cmd_<name>.cpp), each registering itself.
file(GLOB shellmap_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_executable(shellmap ${shellmap_sources})
target_link_libraries(shellmap PRIVATE
  shellmaps_core shellmaps_analysis ShellMaps::Readers ShellMaps::Filters
  Boost::program_options nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOLegacy VTK::IOGeometry
  shellmaps_build_flags)
install(TARGETS shellmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
