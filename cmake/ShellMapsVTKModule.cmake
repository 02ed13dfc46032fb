# shellmaps_add_vtk_module(<module> [LINK <targets>...])
# Builds the VTK module of the current folder: every vtk<Name>.cxx with its vtk<Name>.h
# is a wrapped class (so the ParaView plugin can expose it); every other .cxx/.cpp is a
# private source with its header private. Links the VTK-free libraries given by LINK.
function(shellmaps_add_vtk_module module)
  cmake_parse_arguments(arg "" "" "LINK" ${ARGN})
  file(GLOB class_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/vtk*.cxx")
  set(classes "")
  foreach(src IN LISTS class_sources)
    string(REGEX REPLACE "\\.cxx$" "" cls "${src}")
    list(APPEND classes "${cls}")
  endforeach()
  file(GLOB private_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/[!v]*.cxx" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  file(GLOB private_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/[!v]*.h")
  vtk_module_add_module(${module}
    CLASSES ${classes}
    SOURCES ${private_sources}
    PRIVATE_HEADERS ${private_headers})
  if(arg_LINK)
    vtk_module_link(${module} PUBLIC ${arg_LINK})
  endif()
  vtk_module_include(${module} PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
  vtk_module_compile_options(${module} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
endfunction()
