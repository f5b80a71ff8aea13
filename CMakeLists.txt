cmake_minimum_required(VERSION 3.25)
project(ssfsrvm VERSION 0.1.0 LANGUAGES C CXX)

# SSFSRVM workbench. Dependencies point one way: app -> render -> solver.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SSFSRVM_WERROR "Treat warnings as errors" OFF)
option(SSFSRVM_BUILD_TESTS "Build the test suite" ON)
option(SSFSRVM_BUILD_BENCH "Build the benchmarks" ON)
option(SSFSRVM_BUILD_WORKBENCH "Build the GLFW desktop workbench" ON)
option(SSFSRVM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# Stations and sweeps spread over MPI ranks (issue 11; solver/parallel). Off: a single-process build
# that needs no MPI; the library ssfsrvm_solver stays MPI-free either way.
option(SSFSRVM_MPI "Build the MPI station share and sweep spreading (needs an MPI, e.g. OpenMPI)" OFF)

add_library(ssfsrvm_warnings INTERFACE)
target_compile_options(ssfsrvm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${SSFSRVM_WERROR}>:-Werror>)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED CONFIG)
find_package(ZLIB REQUIRED)
find_package(fmt 9 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(tomlplusplus 3 REQUIRED CONFIG)
find_package(CLI11 2 REQUIRED CONFIG)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(SSFSRVM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
if(SSFSRVM_BUILD_WORKBENCH)
  find_package(glfw3 3.3 REQUIRED CONFIG)
endif()

# Where tests, benchmarks and examples look for the public data set; users may override it.
set(SSFSRVM_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Directory of the shared hulls and experiments")

add_subdirectory(solver)
add_subdirectory(render)
add_subdirectory(app)
if(SSFSRVM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SSFSRVM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The solver must not be able to link graphics: refuse a configuration where it does.
get_target_property(_solver_links ssfsrvm_solver LINK_LIBRARIES)
foreach(_lib IN LISTS _solver_links)
  if(_lib MATCHES "glfw|imgui|IMGUI|OSMESA|OpenGL|^GL|ssfsrvm_render")
    message(FATAL_ERROR "solver/ links ${_lib}: the solver library must stay free of GL, ImGui and GLFW")
  endif()
  if(_lib MATCHES "MPI")
    message(FATAL_ERROR "solver/ links ${_lib}: MPI belongs to ssfsrvm_parallel, not to ssfsrvm_solver")
  endif()
endforeach()
