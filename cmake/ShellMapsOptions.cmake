# Compiler warnings and sanitizers shared by every ShellMaps target.
add_library(shellmaps_build_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(shellmaps_build_flags INTERFACE -Wall -Wextra)
endif()
# -Wpedantic only for the VTK-free libraries: VTK's macros (vtkTypeMacro(...);) trip it.
add_library(shellmaps_pedantic INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(shellmaps_pedantic INTERFACE -Wpedantic)
endif()
install(TARGETS shellmaps_pedantic EXPORT ShellMapsTargets)
if(SHELLMAPS_SANITIZE)
  target_compile_options(shellmaps_build_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(shellmaps_build_flags INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS shellmaps_build_flags EXPORT ShellMapsTargets)
if(SHELLMAPS_FUZZ)
  # Coverage instrumentation for the libraries the fuzzers drive.
  target_compile_options(shellmaps_build_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
