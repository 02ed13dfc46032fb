# shellmaps_parse: VTK-free parsers of mesh text formats (OFF, OBJ with per-corner UVs)
# from an in-memory buffer into a core TriMesh, and the checks that stand before VTK's
# readers (counts, VTK XML arrays, whose compressed blocks need zlib, LZ4 and LZMA, as VTK's
# own compressors do). The VTK readers wrap these; the fuzzers drive them directly.
file(GLOB SHELLMAPS_PARSE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB SHELLMAPS_PARSE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
if(SHELLMAPS_PARSE_SOURCES)
  find_package(ZLIB REQUIRED)
  find_package(LibLZMA REQUIRED)
  find_path(SHELLMAPS_LZ4_INCLUDE_DIR lz4.h REQUIRED)
  find_library(SHELLMAPS_LZ4_LIBRARY NAMES lz4 REQUIRED)
  add_library(shellmaps_parse ${SHELLMAPS_PARSE_SOURCES} ${SHELLMAPS_PARSE_HEADERS})
  set_target_properties(shellmaps_parse PROPERTIES EXPORT_NAME parse VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_link_libraries(shellmaps_parse PUBLIC shellmaps_core PRIVATE $<BUILD_INTERFACE:shellmaps_build_flags> $<BUILD_INTERFACE:shellmaps_pedantic>
    ZLIB::ZLIB LibLZMA::LibLZMA ${SHELLMAPS_LZ4_LIBRARY})
  target_include_directories(shellmaps_parse PRIVATE ${SHELLMAPS_LZ4_INCLUDE_DIR})
  add_library(ShellMaps::parse ALIAS shellmaps_parse)
  install(TARGETS shellmaps_parse EXPORT ShellMapsTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${SHELLMAPS_PARSE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shellmaps/readers/parse)
endif()
