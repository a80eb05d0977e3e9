find_package(Catch2 2.13 REQUIRED)
include(Catch)

# The Catch main, compiled once.
add_library(vfbeam_catch_main OBJECT catch_main.cpp)
target_link_libraries(vfbeam_catch_main PUBLIC Catch2::Catch2)

# The reference CSV files, copied into the repository (see reference/README.md).
set(VFBEAM_REFERENCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/reference")

# The precompiled header of every suite (see vfbeam_add_test_suite).
set(VFBEAM_TEST_PCH_HEADERS <catch2/catch.hpp> <Eigen/Dense> <Eigen/SparseCore> <nlohmann/json.hpp>
    <algorithm> <array> <chrono> <cmath> <cstdio> <filesystem> <fstream> <functional> <limits> <map>
    <memory> <optional> <sstream> <string> <vector>)

# vfbeam_add_test_suite(name SOURCES ... LIBS ... [COST C]): one executable per source folder.
# COST (CTest's estimate, seconds) lets a long suite start first with -j instead of last.
function(vfbeam_add_test_suite name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  set(properties "")
  if(ARG_COST)
    set(properties PROPERTIES COST ${ARG_COST})
  endif()
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:vfbeam_catch_main>)
  # The heavy headers (Catch2, Eigen, nlohmann/json, the standard library's) parsed once for all
  # the suites: the first suite (core_tests) compiles the precompiled header, the others reuse it
  # (the suites share their compiler flags and definitions, which REUSE_FROM needs).
  if(NOT TARGET vfbeam_tests_pch_owner)
    target_precompile_headers(${name} PRIVATE ${VFBEAM_TEST_PCH_HEADERS})
    add_custom_target(vfbeam_tests_pch_owner)
    set_property(GLOBAL PROPERTY VFBEAM_TEST_PCH_TARGET ${name})
  else()
    get_property(owner GLOBAL PROPERTY VFBEAM_TEST_PCH_TARGET)
    target_precompile_headers(${name} REUSE_FROM ${owner})
  endif()
  target_link_libraries(${name} PRIVATE Catch2::Catch2 Eigen3::Eigen nlohmann_json::nlohmann_json ${ARG_LIBS}
                        vfbeam_project_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VFBEAM_REFERENCE_DIR="${VFBEAM_REFERENCE_DIR}"
    VFBEAM_EXECUTABLE="$<TARGET_FILE:vfbeam>")
  # --warn NoTests: a CTest test whose filter matches no Catch test case fails instead of
  # passing with nothing run (a ';' in a test name splits it into a filter that matches none).
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests ${properties})
endfunction()

vfbeam_add_test_suite(core_tests
  SOURCES core/layer_law_test.cpp core/section_test.cpp core/glottal_pattern_test.cpp core/pattern_indicators_test.cpp
          core/posture_equations_test.cpp core/vocal_process_load_test.cpp
  LIBS vfbeam::core)
vfbeam_add_test_suite(solvers_tests
  SOURCES solvers/beam/cubic_test.cpp solvers/beam/linear_solvers_test.cpp solvers/beam/hermite_beam_test.cpp
          solvers/beam/beam_solver_test.cpp solvers/beam/beam_reference_test.cpp
          solvers/posture/posture_test.cpp solvers/coupled/coupled_test.cpp solvers/coupled/coupled_batch_test.cpp
          solvers/coupled/deprecated_names_test.cpp solvers/base/progress_test.cpp
          io/parameter_file_test.cpp io/json_io_test.cpp solvers/beam/beam_variants_test.cpp solvers/beam/timoshenko_test.cpp solvers/beam/energy_ray_test.cpp solvers/coupled/two_way_test.cpp solvers/coupled/plane_derivatives_test.cpp solvers/maps/boundary_tracing_test.cpp
          solvers/inverse/glottis_fit_test.cpp solvers/beam/discretisation_error_test.cpp
  LIBS vfbeam::solvers)
# The phonation reference traces are stored gzipped and read with zlib.
find_package(ZLIB REQUIRED)
vfbeam_add_test_suite(apps_tests
  SOURCES apps/cli_test.cpp apps/posture_cli_test.cpp apps/coupled_cli_test.cpp apps/output_safety_test.cpp apps/batch_cli_test.cpp
          apps/cli_messages_test.cpp apps/paper_events_test.cpp apps/field_flags_test.cpp
          apps/svg_plot_test.cpp apps/compare_test.cpp apps/boundaries_test.cpp apps/fit_cli_test.cpp
          apps/units_test.cpp apps/interrupt_test.cpp apps/phonate_cli_test.cpp
  LIBS vfbeam::cli ZLIB::ZLIB)
add_dependencies(apps_tests vfbeam)
# Phonation (docs/phonation.md): its library suite (also under the sanitizers); the command's
# tests are in apps_tests.
vfbeam_add_test_suite(phonation_tests
  SOURCES core/phonation/tract_test.cpp core/phonation/tbcm_test.cpp core/phonation/body_cover_parameters_test.cpp
          core/phonation/profile_glottis_test.cpp
          solvers/phonation/replay_test.cpp solvers/phonation/phonation_run_test.cpp solvers/phonation/phonation_step_test.cpp
          solvers/phonation/phonation_threshold_test.cpp solvers/phonation/phonation_batch_test.cpp
  LIBS vfbeam::solvers ZLIB::ZLIB nlohmann_json::nlohmann_json)
vfbeam_add_test_suite(continuation_tests
  SOURCES continuation/engine_test.cpp continuation/level_set_test.cpp
  LIBS vfbeam::continuation)
vfbeam_add_test_suite(robustness_tests
  SOURCES robustness/robustness_test.cpp
  LIBS vfbeam::solvers
  COST 1000)

# The installed package from another project (not under the sanitizers: the consumer is built
# without them and could not link their instrumented libraries).
if(NOT VFBEAM_SANITIZE)
  add_test(NAME install:consumer_project
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
endif()

# The Python package's pytest suite, one CTest test per file, with Debian's python3 (numpy,
# pytest and matplotlib come from Debian).
if(TARGET vfbeam_python_module)
  file(GLOB VFBEAM_PYTESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(test_file IN LISTS VFBEAM_PYTESTS)
    get_filename_component(test_name "${test_file}" NAME_WE)
    add_test(NAME python:${test_name}
             COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider "${test_file}"
             WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/python")
    set_tests_properties(python:${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VFBEAM_EXECUTABLE=$<TARGET_FILE:vfbeam>;MPLBACKEND=Agg")
  endforeach()
endif()
