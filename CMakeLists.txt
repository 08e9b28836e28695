## Suture: large-deformation soft-tissue mechanics of wound suturing, on deal.II.
##
## Layout: one library built from every .cc under source/ (one folder per
## module; headers in include/suture/<module>/), a thin executable from
## source/main.cc, and the test suite in tests/ picked up with
## deal.II's testing macros.  Configure one build directory per build type:
##   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release   (main runs)
##   cmake -S . -B build/debug   -DCMAKE_BUILD_TYPE=Debug     (tests)
cmake_minimum_required(VERSION 3.18)

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # paths under the source tree hashed relative to it, and the working
  # directory not hashed: a fresh clone elsewhere (CI) reuses the cache
  set(CMAKE_CXX_COMPILER_LAUNCHER
    "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}"
    "CCACHE_NOHASHDIR=true" "${CCACHE_PROGRAM}")
endif()

project(suture LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE MATCHES "^(Debug|Release)$")
  message(FATAL_ERROR
    "CMAKE_BUILD_TYPE must be Debug (tests, deal.II assertions on) or "
    "Release (production runs); got '${CMAKE_BUILD_TYPE}'.")
endif()

find_package(Eigen3 REQUIRED NO_MODULE)

# CHOLMOD (SuiteSparse, which deal.II's UMFPACK comes with): the sparse
# Cholesky factorisation of the direct solves
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

file(GLOB_RECURSE SUTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM SUTURE_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)

add_library(suture_core SHARED ${SUTURE_SOURCES})
target_include_directories(suture_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(suture_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(suture_core Eigen3::Eigen ${CHOLMOD_LIBRARY})
deal_ii_setup_target(suture_core)

add_executable(suture ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(suture suture_core)
deal_ii_setup_target(suture)

# benchmarks/: measurements, not tests (built on request, Release)
add_executable(benchmark_assembly EXCLUDE_FROM_ALL
  ${CMAKE_SOURCE_DIR}/benchmarks/assembly_threads.cc)
target_link_libraries(benchmark_assembly suture_core)
deal_ii_setup_target(benchmark_assembly)

enable_testing()
add_subdirectory(tests)
