# pvpython / pvbatch tests of the plugin: every test_*.py here is one CTest test.
find_program(PVPYTHON_EXECUTABLE pvpython)
find_program(PVBATCH_EXECUTABLE pvbatch)
file(GLOB py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(t IN LISTS py_tests)
  get_filename_component(n "${t}" NAME_WE)
  add_test(NAME python.${n} COMMAND ${PVPYTHON_EXECUTABLE} --force-offscreen-rendering "${t}")
  set_tests_properties(python.${n} PROPERTIES ENVIRONMENT
    "SHELLMAPS_PLUGIN=${SHELLMAPS_PLUGIN_DIR}/ShellMaps.so;SHELLMAPS_SHARED_MESHES=${SHELLMAPS_SHARED_MESHES};SHELLMAPS_SOURCE_DIR=${PROJECT_SOURCE_DIR};SHELLMAPS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;SHELLMAP_EXE=$<TARGET_FILE:shellmap>")
endforeach()
