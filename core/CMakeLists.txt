# shellmaps_core: the VTK-free library (plain Eigen arrays in, small result structs out).
# One concept per file pair core/<folder>/<name>.h + .cpp, one folder per concept layer; the
# glob keeps this list from being a merge point. The test core.no_vtk_include checks that
# nothing here includes VTK.
file(GLOB_RECURSE SHELLMAPS_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB_RECURSE SHELLMAPS_CORE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(shellmaps_core ${SHELLMAPS_CORE_SOURCES} ${SHELLMAPS_CORE_HEADERS})
add_library(ShellMaps::core ALIAS shellmaps_core)
set_target_properties(shellmaps_core PROPERTIES EXPORT_NAME core OUTPUT_NAME shellmaps_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(shellmaps_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/shellmaps>)
target_link_libraries(shellmaps_core
  PUBLIC Eigen3::Eigen
  PRIVATE SuiteSparse::CHOLMOD SuiteSparse::SPQR CGAL::CGAL Threads::Threads ${CMAKE_DL_LIBS}
  $<BUILD_INTERFACE:shellmaps_build_flags> $<BUILD_INTERFACE:shellmaps_pedantic>)
install(TARGETS shellmaps_core EXPORT ShellMapsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shellmaps/core
  FILES_MATCHING PATTERN "*.h")

# The build fails when core/ includes a VTK header (the same check runs as a test).
add_custom_target(shellmaps_core_no_vtk ALL
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckNoVTK.cmake
  COMMENT "Checking that core/ includes no VTK header")
# The build fails when a file of core/ includes a folder of its own level or a higher one
# (core/layers.txt; the same check runs as a test). Every build of the library runs it.
add_custom_target(shellmaps_core_layers
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake
  COMMENT "Checking that core/ includes point down only")
add_dependencies(shellmaps_core shellmaps_core_layers)
set_source_files_properties(base/version.cpp PROPERTIES COMPILE_DEFINITIONS SHELLMAPS_VERSION="${PROJECT_VERSION}")
# The stretch kernel's lanes vectorize only when sqrt need not set errno and comparisons may
# be evaluated unconditionally (no floating-point traps; neither is used here), and without
# CGAL's -frounding-math (this file does no interval arithmetic).
set_source_files_properties(stretch/tet_stretch.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-fno-rounding-math")
