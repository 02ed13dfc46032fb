# shellmaps_parse: VTK-free parsers of mesh text formats (OFF, OBJ with per-corner UVs)
# from an in-memory buffer into a core TriMesh. The VTK readers wrap these; the fuzzers
# drive them directly.
file(GLOB SHELLMAPS_PARSE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB SHELLMAPS_PARSE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
if(SHELLMAPS_PARSE_SOURCES)
  add_library(shellmaps_parse ${SHELLMAPS_PARSE_SOURCES} ${SHELLMAPS_PARSE_HEADERS})
  set_target_properties(shellmaps_parse PROPERTIES EXPORT_NAME parse VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_link_libraries(shellmaps_parse PUBLIC shellmaps_core PRIVATE $<BUILD_INTERFACE:shellmaps_build_flags> $<BUILD_INTERFACE:shellmaps_pedantic>)
  add_library(ShellMaps::parse ALIAS shellmaps_parse)
  install(TARGETS shellmaps_parse EXPORT ShellMapsTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${SHELLMAPS_PARSE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shellmaps/readers/parse)
endif()
