# One test executable per layer; test files are named after the concept they test
# (tests/core/tet_stretch_test.cpp tests core/stretch/tet_stretch.h). Shared helpers in tests/support.
set(shellmaps_test_defs
  SHELLMAPS_SHARED_MESHES="${SHELLMAPS_SHARED_MESHES}"
  SHELLMAPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHELLMAPS_BASELINES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")

function(shellmaps_add_test_executable name folder)
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp")
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_compile_definitions(${name} PRIVATE ${shellmaps_test_defs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main shellmaps_build_flags)
  gtest_discover_tests(${name} TEST_PREFIX "${folder}." DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "SHELLMAPS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp"
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")  # GTEST_SKIP shows as skipped in CTest's summary
endfunction()

file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")
shellmaps_add_test_executable(core_tests core shellmaps_core shellmaps_analysis)
if(TARGET shellmaps_parse)
  shellmaps_add_test_executable(parse_tests parse shellmaps_parse)
endif()
add_test(NAME core.no_vtk_include
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/core -P ${PROJECT_SOURCE_DIR}/cmake/CheckNoVTK.cmake)
add_test(NAME core.layered_includes
  COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/core -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)
# The layer check itself: a small tree with one upward and one sideways include, each named
# with its file and line, and downward / same-folder includes left alone.
set(layer_fixture "${CMAKE_CURRENT_BINARY_DIR}/core_layers_fixture")
file(REMOVE_RECURSE "${layer_fixture}")
file(WRITE "${layer_fixture}/layers.txt" "0 low\n1 mid other\n2 top\n")
file(WRITE "${layer_fixture}/low/a.h" "#pragma once\n#include \"core/low/b.h\"\n")
file(WRITE "${layer_fixture}/low/b.h" "#pragma once\n")
file(WRITE "${layer_fixture}/low/up.h" "#pragma once\n\n#include \"core/top/e.h\"\n")
file(WRITE "${layer_fixture}/mid/c.cpp" "// [x;\n#include \"core/low/a.h\"\n#include \"core/other/d.h\"\n")
file(WRITE "${layer_fixture}/other/d.h" "#pragma once\n")
file(WRITE "${layer_fixture}/top/e.h" "#include \"core/mid/c.h\"\n#include \"core/low/a.h\"\n")
add_test(NAME core.layered_includes_rejects_upward_and_sideways
  COMMAND ${CMAKE_COMMAND} -DDIR=${layer_fixture} -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)
set_tests_properties(core.layered_includes_rejects_upward_and_sideways PROPERTIES
  PASS_REGULAR_EXPRESSION "core/low/up.h:3: upward include of core/top/e.h.*core/mid/c.cpp:3: sideways include of core/other/d.h"
  FAIL_REGULAR_EXPRESSION "a.h:|e.h:[0-9]|c.cpp:2")

# The seed corpora of the VTK-free fuzzers (the parsers, the PLY and header-count checks,
# the mesh checks) replayed without libFuzzer, as fuzz.vtk_xml_files_corpus below does.
if(TARGET shellmaps_parse)
  file(GLOB fuzz_replay_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/fuzz/fuzz_*.cpp")
  list(FILTER fuzz_replay_sources EXCLUDE REGEX "fuzz_vtk_xml_files\\.cpp$")
  foreach(src IN LISTS fuzz_replay_sources)
    get_filename_component(n "${src}" NAME_WE)
    string(REGEX REPLACE "^fuzz_" "" short "${n}")
    add_executable(${n}_replay "${src}" "${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp")
    target_link_libraries(${n}_replay PRIVATE shellmaps_core shellmaps_parse shellmaps_build_flags)
    add_test(NAME fuzz.${short}_corpus COMMAND ${n}_replay "${PROJECT_SOURCE_DIR}/fuzz/corpus/${n}")
  endforeach()
endif()

if(SHELLMAPS_HAVE_VTK)
  shellmaps_add_test_executable(readers_tests readers shellmaps_core shellmaps_parse ShellMaps::Readers
    VTK::CommonCore VTK::CommonDataModel VTK::IOCore VTK::IOXML VTK::IOLegacy VTK::IOGeometry)
  shellmaps_add_test_executable(filters_tests filters shellmaps_core shellmaps_analysis
    ShellMaps::Readers ShellMaps::Filters
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::FiltersCore)
  shellmaps_add_test_executable(cli_tests cli shellmaps_core nlohmann_json::nlohmann_json
    ShellMaps::Readers ShellMaps::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
  if(TARGET cli_tests)
    target_compile_definitions(cli_tests PRIVATE SHELLMAP_EXE="$<TARGET_FILE:shellmap>")
    add_dependencies(cli_tests shellmap)
  endif()
  # The .vtu / .vtp fuzzer's seed corpus (valid shells, the catalogue's crash cases) replayed
  # without libFuzzer, so every test run feeds them through the CLI's reader path.
  add_executable(fuzz_vtk_xml_files_replay "${PROJECT_SOURCE_DIR}/fuzz/fuzz_vtk_xml_files.cpp"
    "${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp" "${PROJECT_SOURCE_DIR}/apps/shellmap/shell_file.cpp")
  target_link_libraries(fuzz_vtk_xml_files_replay PRIVATE shellmaps_core ShellMaps::Readers ShellMaps::Filters
    VTK::IOXML shellmaps_build_flags)
  add_test(NAME fuzz.vtk_xml_files_corpus
    COMMAND fuzz_vtk_xml_files_replay "${PROJECT_SOURCE_DIR}/fuzz/corpus/fuzz_vtk_xml_files")
endif()

if(SHELLMAPS_HAVE_PARAVIEW)
  add_subdirectory(python)
endif()

# The distributed solve (PETSc over MPI): one gtest executable run on 1 and on 2 ranks.
if(SHELLMAPS_HAVE_PETSC)
  file(GLOB dist_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/distributed/*.cpp")
  add_executable(distributed_tests ${dist_srcs})
  target_include_directories(distributed_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_compile_definitions(distributed_tests PRIVATE ${shellmaps_test_defs})
  target_link_libraries(distributed_tests PRIVATE shellmaps_distributed shellmaps_core shellmaps_parse GTest::gtest shellmaps_build_flags)
  foreach(np 1 2)
    add_test(NAME distributed.np${np} COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np ${np}
      $<TARGET_FILE:distributed_tests>)
    set_tests_properties(distributed.np${np} PROPERTIES TIMEOUT 600
      # OpenMPI and PETSc keep allocations until exit: no leak check under ASan (scripts/sanitize).
      ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1;SHELLMAPS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endforeach()
endif()
