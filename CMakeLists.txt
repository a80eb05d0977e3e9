cmake_minimum_required(VERSION 3.20)
project(vfbeam VERSION 0.1.0 LANGUAGES CXX)

option(VFBEAM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(VFBEAM_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(VFBEAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VFBEAM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(VFBEAM_BUILD_PYTHON "Build the Python package (python/) when pybind11 is installed" ON)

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
find_package(Ceres 2.0 REQUIRED)

add_subdirectory(core)
add_subdirectory(continuation)
add_subdirectory(solvers)
add_subdirectory(io)
add_subdirectory(umbrella)
add_subdirectory(apps)

# The Python package, for Debian's python3 (whose numpy, pytest and matplotlib the package and
# its tests use), unless another interpreter is named with -DPYTHON_EXECUTABLE. Not under the
# sanitizers: the interpreter would have to preload their runtimes.
if(VFBEAM_BUILD_PYTHON AND NOT VFBEAM_SANITIZE)
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found: the Python package is not built (apt-get install pybind11-dev)")
  endif()
endif()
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
