cmake_minimum_required(VERSION 3.20)
project(vfbeam VERSION 0.1.0 LANGUAGES CXX)

option(VFBEAM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(VFBEAM_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(VFBEAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VFBEAM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Position-independent code everywhere: the static libraries link into shared objects too
# (a consumer's plugin, the Python extension).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
set(VFBEAM_GENERATED_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/include")
configure_file(cmake/version.hpp.in "${VFBEAM_GENERATED_INCLUDE_DIR}/vfbeam/version.hpp" @ONLY)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

include(VfbeamWarnings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(solvers)
add_subdirectory(continuation)
add_subdirectory(apps)
include(VfbeamInstall)

if(VFBEAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VFBEAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VFBEAM_FUZZ needs clang (configure with CXX=clang++)")
  endif()
  add_subdirectory(tests/fuzz)
endif()

if(VFBEAM_BUILD_BENCH)
  find_package(benchmark CONFIG)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
