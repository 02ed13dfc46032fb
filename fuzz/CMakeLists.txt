# libFuzzer targets (clang): fuzz_<name>.cpp each, over the VTK-free parsers and checks.
file(GLOB fuzz_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
foreach(src IN LISTS fuzz_sources)
  get_filename_component(n "${src}" NAME_WE)
  add_executable(${n} ${src})
  target_compile_options(${n} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${n} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${n} PRIVATE shellmaps_core shellmaps_parse)
endforeach()
