cmake_minimum_required(VERSION 3.16)
project(ShellMaps VERSION 0.1.0 DESCRIPTION "Low-distortion shell maps of triangle meshes" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SHELLMAPS_CORE_ONLY "Build only the VTK-free libraries and their tests" OFF)
option(SHELLMAPS_USE_PARAVIEW "Build against ParaView's VTK and build the plugin when ParaView is found" ON)
option(SHELLMAPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHELLMAPS_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SHELLMAPS_BUILD_TESTS "Build the tests" ON)
option(SHELLMAPS_BUILD_BENCH "Build the benchmarks" ON)
option(SHELLMAPS_USE_PETSC "Build the distributed Poisson solve (MPI + PETSc) when PETSc is found" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(ShellMapsOptions)

# Everything lands in one tree so the CLI, the plugin and the tests find each other.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(SHELLMAPS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/ShellMaps")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(SPQR REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Where the shared meshes live (tests use them when the folder exists).
set(SHELLMAPS_SHARED_MESHES "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
  "Folder of the shared real meshes")

if(SHELLMAPS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(core)

# Optional: the distributed Poisson solve (distributed/, PETSc over MPI). Without PETSc the
# project builds as before and the generator's Solver "distributed" reports that it is unavailable.
set(SHELLMAPS_HAVE_PETSC OFF)
if(SHELLMAPS_USE_PETSC)
  find_package(PkgConfig QUIET)
  find_package(MPI QUIET COMPONENTS CXX)
  if(PKG_CONFIG_FOUND AND MPI_CXX_FOUND)
    pkg_check_modules(PETSC QUIET IMPORTED_TARGET PETSc)
  endif()
  if(PETSC_FOUND)
    set(SHELLMAPS_HAVE_PETSC ON)
    message(STATUS "ShellMaps: PETSc ${PETSC_VERSION} found, building the distributed solve")
    add_subdirectory(distributed)
  else()
    message(STATUS "ShellMaps: PETSc not found, the distributed solve is unavailable")
  endif()
endif()
add_subdirectory(analysis)
add_subdirectory(readers/parse)

set(SHELLMAPS_HAVE_VTK OFF)
set(SHELLMAPS_HAVE_PARAVIEW OFF)
if(NOT SHELLMAPS_CORE_ONLY)
  # ParaView first, so VTK resolves to ParaView's own VTK (two VTKs in one process crash).
  if(SHELLMAPS_USE_PARAVIEW)
    find_package(ParaView 5.10 QUIET COMPONENTS RemotingCore RemotingServerManager)
  endif()
  if(ParaView_FOUND)
    set(SHELLMAPS_HAVE_PARAVIEW ON)
    message(STATUS "ShellMaps: building against ParaView ${ParaView_VERSION} (VTK ${VTK_VERSION}) with the plugin")
  else()
    message(STATUS "ShellMaps: ParaView not found, building filters and CLI against a plain VTK")
  endif()
  find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonSystem
    IOCore IOGeometry IOPLY IOXML IOLegacy
    FiltersCore FiltersGeneral FiltersModeling FiltersSources
    OPTIONAL_COMPONENTS ParallelMPI)
  set(SHELLMAPS_HAVE_VTK ON)
  find_package(Boost 1.70 REQUIRED COMPONENTS program_options)

  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/readers/vtk.module"
                 "${CMAKE_CURRENT_SOURCE_DIR}/filters/vtk.module"
    REQUEST_MODULES ShellMaps::Readers ShellMaps::Filters
    PROVIDES_MODULES shellmaps_vtk_modules
    HIDE_MODULES_FROM_CACHE ON)
  vtk_module_build(
    MODULES ${shellmaps_vtk_modules}
    INSTALL_EXPORT ShellMapsVTK
    CMAKE_DESTINATION "${SHELLMAPS_CMAKE_DIR}"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/shellmaps/vtk"
    VERSION ${PROJECT_VERSION})

  add_subdirectory(apps)
  if(SHELLMAPS_HAVE_PARAVIEW)
    add_subdirectory(paraview_plugin)
  endif()
endif()

if(SHELLMAPS_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SHELLMAPS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SHELLMAPS_BUILD_BENCH AND NOT SHELLMAPS_CORE_ONLY)
  add_subdirectory(bench)
endif()

# The exported package: find_package(ShellMaps).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ShellMapsConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/ShellMapsConfig.cmake" INSTALL_DESTINATION "${SHELLMAPS_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ShellMapsConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(EXPORT ShellMapsTargets NAMESPACE ShellMaps:: DESTINATION "${SHELLMAPS_CMAKE_DIR}")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ShellMapsConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/ShellMapsConfigVersion.cmake"
              cmake/FindCHOLMOD.cmake cmake/FindSPQR.cmake
        DESTINATION "${SHELLMAPS_CMAKE_DIR}")
export(EXPORT ShellMapsTargets NAMESPACE ShellMaps:: FILE "${CMAKE_BINARY_DIR}/ShellMapsTargets.cmake")
