# pvpython / pvbatch tests of the plugin: every test_*.py here is one CTest test.
#   test_render_*.py run under scripts/with-xvfb (a real X display; no EGL or OSMesa build here),
#   test_mpi_*.py start `mpiexec -np 2 pvbatch` themselves and compare with a serial run
#   (test_mpi_distributed_*.py only in builds with PETSc),
#   the others run in pvpython with offscreen rendering.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
find_program(XVFB_EXECUTABLE Xvfb)
find_program(MPIEXEC_PROGRAM NAMES mpiexec mpirun)
file(GLOB py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(t IN LISTS py_tests)
  get_filename_component(n "${t}" NAME_WE)
  if(n MATCHES "^test_render_")
    if(NOT XVFB_EXECUTABLE)
      message(STATUS "Xvfb not found: ${n} not registered")
      continue()
    endif()
    set(cmd bash "${PROJECT_SOURCE_DIR}/scripts/with-xvfb" ${PVPYTHON_EXECUTABLE} "${t}")
  elseif(n MATCHES "^test_mpi_" AND NOT MPIEXEC_PROGRAM)
    message(STATUS "mpiexec not found: ${n} not registered")
    continue()
  elseif(n MATCHES "^test_mpi_distributed" AND NOT SHELLMAPS_HAVE_PETSC)
    message(STATUS "built without PETSc: ${n} not registered")
    continue()
  else()
    set(cmd ${PVPYTHON_EXECUTABLE} --force-offscreen-rendering "${t}")
  endif()
  add_test(NAME python.${n} COMMAND ${cmd})
  if(n MATCHES "^test_render_")  # two servers started together could pick the same display
    set_tests_properties(python.${n} PROPERTIES RESOURCE_LOCK xvfb)
  endif()
  set_tests_properties(python.${n} PROPERTIES TIMEOUT 900 ENVIRONMENT
    "SHELLMAPS_PLUGIN=${SHELLMAPS_PLUGIN_DIR}/ShellMaps.so;SHELLMAPS_SHARED_MESHES=${SHELLMAPS_SHARED_MESHES};SHELLMAPS_SOURCE_DIR=${PROJECT_SOURCE_DIR};SHELLMAPS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;SHELLMAP_EXE=$<TARGET_FILE:shellmap>;SHELLMAPS_PVBATCH=${PVBATCH_EXECUTABLE};SHELLMAPS_PVPYTHON=${PVPYTHON_EXECUTABLE};SHELLMAPS_MPIEXEC=${MPIEXEC_PROGRAM}")
endforeach()
