# shellmaps_distributed: the Poisson shell (spec §3) solved over MPI by PETSc, on a mesh
# partitioned over the ranks. VTK-free like core/, which it builds on; PETSc stays out of core.
file(GLOB SHELLMAPS_DISTRIBUTED_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB SHELLMAPS_DISTRIBUTED_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(shellmaps_distributed ${SHELLMAPS_DISTRIBUTED_SOURCES} ${SHELLMAPS_DISTRIBUTED_HEADERS})
add_library(ShellMaps::distributed ALIAS shellmaps_distributed)
set_target_properties(shellmaps_distributed PROPERTIES EXPORT_NAME distributed OUTPUT_NAME shellmaps_distributed
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(shellmaps_distributed
  PUBLIC shellmaps_core MPI::MPI_CXX
  PRIVATE PkgConfig::PETSC $<BUILD_INTERFACE:shellmaps_build_flags>)
install(TARGETS shellmaps_distributed EXPORT ShellMapsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SHELLMAPS_DISTRIBUTED_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shellmaps/distributed)
