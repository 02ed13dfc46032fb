include(ShellMapsVTKModule)
shellmaps_add_vtk_module(ShellMaps::Filters LINK shellmaps_core shellmaps_analysis)
# Solver "distributed" of vtkShellGenerator (filters/distributed_shell.cxx): PETSc over VTK's MPI.
if(SHELLMAPS_HAVE_PETSC AND TARGET VTK::ParallelMPI)
  vtk_module_link(ShellMaps::Filters PRIVATE shellmaps_distributed VTK::ParallelMPI)
  vtk_module_definitions(ShellMaps::Filters PRIVATE SHELLMAPS_HAVE_DISTRIBUTED=1)
  message(STATUS "ShellMaps: Shell Generator's Solver 'distributed' is available")
endif()
