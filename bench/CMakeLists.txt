# Benchmarks: one executable per bench_<name>.cpp; each prints ratios against a baseline
# measured in the same process (never timed tests). Run them from build/bin on a quiet machine
# (e.g. build/bin/bench_barrier --quick); each says its usage in its first comment.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(src IN LISTS bench_sources)
  get_filename_component(n "${src}" NAME_WE)
  add_executable(${n} ${src})
  target_compile_definitions(${n} PRIVATE SHELLMAPS_SHARED_MESHES="${SHELLMAPS_SHARED_MESHES}")
  target_link_libraries(${n} PRIVATE shellmaps_core shellmaps_analysis ShellMaps::Readers ShellMaps::Filters VTK::IOXML
    SuiteSparse::CHOLMOD SuiteSparse::SPQR VTK::CommonCore shellmaps_build_flags)
endforeach()
# bench_distributed (PETSc over MPI) only when the distributed solve is built.
if(TARGET bench_distributed)
  if(SHELLMAPS_HAVE_PETSC)
    target_link_libraries(bench_distributed PRIVATE shellmaps_distributed)
  else()
    set_target_properties(bench_distributed PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()
