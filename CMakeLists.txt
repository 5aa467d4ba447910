cmake_minimum_required(VERSION 3.22)
project(riser_dsmc VERSION 0.1.0 LANGUAGES C CXX)

# Build configuration ---------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A compiler cache, where one is installed, makes rebuilds of an unchanged tree cheap.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(RISER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RISER_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The checked builds of issue #24 (./test.sh --sanitize, build-asan/): every object with
# AddressSanitizer and UndefinedBehaviorSanitizer, stopping at the first report (no recovery);
# RISER_FUZZ adds the libFuzzer targets of tests/fuzz (clang only) and implies RISER_SANITIZE.
option(RISER_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(RISER_FUZZ "Build the libFuzzer targets (clang); implies RISER_SANITIZE" OFF)
if(RISER_FUZZ)
  set(RISER_SANITIZE ON)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RISER_FUZZ needs clang for libFuzzer: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
endif()
if(RISER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: each one is used for what it is best at (see README, "Dependencies").
find_package(Eigen3 3.3 REQUIRED NO_MODULE)   # small dense vectors, sparse fallback solver
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)   # fast Poisson solves, spectra
find_package(HDF5 REQUIRED COMPONENTS C)      # run output
find_package(GSL REQUIRED)                    # quadrature, root finding, special functions
find_package(yaml-cpp REQUIRED)               # input files
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 CONFIG QUIET)              # header-only; Debian ships no config file
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# One warning policy for every target.
add_library(riser_warnings INTERFACE)
target_compile_options(riser_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Modules, in dependency order (CONVENTIONS.md, pattern 15).
add_subdirectory(core)
add_subdirectory(gas)
add_subdirectory(agglomeration)
add_subdirectory(particles)
add_subdirectory(dsmc)
add_subdirectory(dem)
add_subdirectory(postproc)
add_subdirectory(app)
if(RISER_FUZZ)
  # Coverage feedback for the fuzzer from the input layer: the loader and units (core) and the
  # case validation (app). The physics modules run under the sanitizers without it, so the
  # fast tests of the same build are not slowed by it.
  foreach(lib riser_core riser_app)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

if(RISER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(RISER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
