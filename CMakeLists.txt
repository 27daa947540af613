cmake_minimum_required(VERSION 3.20)
project(homap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HOMAP_BUILD_TESTS "Build the GoogleTest suites (when GoogleTest is found)" ON)
option(HOMAP_BUILD_BENCH "Build the benchmarks (when Google Benchmark is found)" ON)
option(HOMAP_BUILD_PYTHON "Build the pybind11 extension (when pybind11 is found)" ON)
option(HOMAP_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
if(HOMAP_WERROR)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)

# Third-party packages, all from Debian (scripts/install-deps.sh; their weight: docs/dependencies.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
include(cmake/homap_cholmod.cmake)  # homap::cholmod, shared with the installed package config
if(NOT HOMAP_CHOLMOD_FOUND)
  message(FATAL_ERROR "CHOLMOD not found (Debian: libsuitesparse-dev)")
endif()
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h REQUIRED)

# One static library per pipeline stage: src/<stage>/ implements include/homap/<stage>.h.
function(homap_stage NAME)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${NAME}/*.cpp)
  if(NOT _src)  # a stage still without sources (only during development)
    add_library(homap_${NAME} INTERFACE)
    target_include_directories(homap_${NAME} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(homap_${NAME} INTERFACE Eigen3::Eigen ${ARG_DEPS})
  else()
    add_library(homap_${NAME} STATIC ${_src})
    target_include_directories(homap_${NAME} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(homap_${NAME} PUBLIC Eigen3::Eigen ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    target_compile_features(homap_${NAME} PUBLIC cxx_std_${CMAKE_CXX_STANDARD})
  endif()
  set_target_properties(homap_${NAME} PROPERTIES EXPORT_NAME ${NAME})  # homap::<stage> when installed
  set_property(GLOBAL APPEND PROPERTY HOMAP_STAGE_TARGETS homap_${NAME})
endfunction()

homap_stage(surface)                                                        # immutable halfedge surface
homap_stage(io        DEPS homap_surface)                                    # OBJ/OFF/PLY, loop files
homap_stage(generate  DEPS homap_surface)                                    # procedural surfaces, subdivision
homap_stage(operators DEPS homap_surface homap::cholmod)                     # cotan Laplacian, mass, Cholesky
homap_stage(homology  DEPS homap_surface)                                   # tree-cotree basis, intersection form
homap_stage(harmonic  DEPS homap_homology homap_operators)                  # harmonic cohomology basis, potentials
homap_stage(paths     DEPS homap_homology PRIVATE_DEPS fmt::fmt)            # homology-constrained shortest loops, transfer
homap_stage(matching  DEPS Threads::Threads)                                # exact symplectic matching solver
homap_stage(maps      DEPS homap_harmonic homap_operators PRIVATE_DEPS homap_io embree fmt::fmt) # input maps, transport
homap_stage(degrade   DEPS homap_maps)                                     # sampling, outliers, geodesic noise (Fig. 12)
homap_stage(infer     DEPS homap_maps homap_matching homap_io nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
homap_stage(result_format DEPS homap_infer nlohmann_json::nlohmann_json PRIVATE_DEPS homap_io fmt::fmt) # result.json, solve files
homap_stage(fields    DEPS homap_harmonic homap_paths homap_io PRIVATE_DEPS fmt::fmt)                  # harmonic and direction fields transferred by M̄ (Sec. 6.3)
homap_stage(cut_graph DEPS homap_paths homap_maps PRIVATE_DEPS fmt::fmt)     # compatible cut graphs (Sec. 6.4)
homap_stage(homeomorphism DEPS homap_cut_graph homap_operators PRIVATE_DEPS fmt::fmt) # bijective map A <-> B
homap_stage(report    DEPS homap_result_format homap_paths homap_io homap_homeomorphism homap_layout nlohmann_json::nlohmann_json
                      PRIVATE_DEPS fmt::fmt)                                # HTML report (cut graphs too), exports
homap_stage(layout    DEPS homap_cut_graph PRIVATE_DEPS homap_io fmt::fmt)   # layout transfer (Sec. 6.5)
include(report/viewer/viewer.cmake)                                         # three.js viewer bundled into homap_report

add_library(homap INTERFACE)
target_link_libraries(homap INTERFACE homap_surface homap_io homap_generate homap_operators homap_homology
                      homap_harmonic homap_matching homap_maps homap_degrade homap_infer homap_result_format homap_report
                      homap_paths homap_fields homap_cut_graph homap_homeomorphism homap_layout)
add_library(homap::homap ALIAS homap)

# The command-line tool: cli/main.cpp dispatches to one file per subcommand.
file(GLOB HOMAP_CLI_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(homap_cli ${HOMAP_CLI_SRC})
set_target_properties(homap_cli PROPERTIES OUTPUT_NAME homap)
target_link_libraries(homap_cli PRIVATE homap CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
# Unity batches for cold builds: CLI11 and nlohmann-json are compiled again in every cli/*.cpp, Eigen's headers
# and dense decompositions in every stage file; a batch parses and instantiates them once (measured:
# docs/dependencies.md, "Set-up time"). Every target of more than one file gets them, new files join automatically
# (the globs above); a target of four or more files gets two batches so that both cores have one. Off by default
# under a compiler launcher, where ccache makes cold builds cheap and a batch would make each edit recompile half
# the target. Files of one target share one translation unit: file-local names must differ between them.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_homap_unity_default OFF)
else()
  set(_homap_unity_default ON)
endif()
option(HOMAP_UNITY "Compile each stage library's and the CLI's files in one or two unity batches" ${_homap_unity_default})
if(HOMAP_UNITY)
  get_property(_homap_stages GLOBAL PROPERTY HOMAP_STAGE_TARGETS)
  foreach(_target homap_cli ${_homap_stages})
    get_target_property(_type ${_target} TYPE)
    if(_type STREQUAL "INTERFACE_LIBRARY")
      continue()
    endif()
    get_target_property(_files ${_target} SOURCES)
    list(FILTER _files INCLUDE REGEX "\\.(cpp|cxx)$")
    list(LENGTH _files _n)
    if(_n LESS 2)
      continue()
    elseif(_n LESS 4)
      set(_batch ${_n})
    else()
      math(EXPR _batch "(${_n} + 1) / 2")
    endif()
    set_target_properties(${_target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${_batch})
  endforeach()
endif()

include(cmake/install.cmake)  # cmake --install: headers, libraries, the executable, homapConfig.cmake

# Test-only and optional packages are looked up here: what is missing is skipped with a message, so that a
# user's set-up (scripts/install-deps.sh without --dev) builds the CLI. scripts/test.sh installs them all.
if(HOMAP_BUILD_TESTS)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "GoogleTest not found: tests skipped (scripts/test.sh installs libgtest-dev)")
  endif()
endif()
if(HOMAP_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks skipped (scripts/test.sh installs libbenchmark-dev)")
  endif()
endif()
if(HOMAP_BUILD_PYTHON)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter with Debian's numpy")
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found: Python package skipped (scripts/install-deps.sh --python)")
  endif()
endif()
