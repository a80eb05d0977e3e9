# The numerics, one static library per subsystem, each with its folder
# solvers/<subsystem>/{include/vfbeam/solvers/<subsystem>,src} (docs/layout.md). Each links only
# the subsystems below it, so a header of a higher one is not on a lower one's include path:
#
#   solver_base   SolverStatus, which every solve reports
#   beam          -> solver_base, core            elements, contact, Newton, LDLᵀ, energy ray
#   posture       -> solver_base, core            static solve, relaxation, fixed step
#   coupled       -> beam, posture, continuation  the coupled model, its continuation problem, batch
#   maps          -> coupled                      boundary tracing
#   inverse       -> coupled                      observation, misfit, identifiability, fit
#   phonation     -> coupled                      the sample loop, runs, measures, threshold
#
# The presentation (JSON summaries, result tables, the parameter file) is vfbeam::io (io/),
# above all of them; vfbeam::solvers (umbrella/) is the whole library for existing users.

# vfbeam_add_solver_library(name [FOLDER folder] SOURCES ... PUBLIC ... PRIVATE ...): the library
# vfbeam_<name> (vfbeam::<name>, exported as such) of the folder <folder>/ (default <name>/).
function(vfbeam_add_solver_library name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_FOLDER)
    set(ARG_FOLDER ${name})
  endif()
  add_library(vfbeam_${name} ${ARG_SOURCES})
  add_library(vfbeam::${name} ALIAS vfbeam_${name})
  set_target_properties(vfbeam_${name} PROPERTIES EXPORT_NAME ${name})
  # The forwarding headers of the old flat paths (umbrella/forwarding/) are on every subsystem's
  # path, so that code written against vfbeam/solvers/<name>.hpp still compiles; each forwards
  # to the new path, which is found only where the subsystem links its target.
  target_include_directories(vfbeam_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${ARG_FOLDER}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/umbrella/forwarding/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(vfbeam_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:vfbeam_project_options>)
  target_compile_features(vfbeam_${name} PUBLIC cxx_std_20)
endfunction()

vfbeam_add_solver_library(solver_base FOLDER base
  SOURCES base/src/solver_status.cpp)

vfbeam_add_solver_library(beam
  SOURCES beam/src/cubic.cpp beam/src/sparse_ldlt.cpp beam/src/banded_ldlt.cpp beam/src/hermite_beam.cpp
          beam/src/energy_ray.cpp beam/src/beam_solver.cpp beam/src/beam_solution.cpp
          beam/src/discretisation_error.cpp beam/src/beam_run.cpp
  PUBLIC vfbeam::solver_base vfbeam::core Eigen3::Eigen
  PRIVATE CHOLMOD::CHOLMOD)

vfbeam_add_solver_library(posture
  SOURCES posture/src/posture_static_solver.cpp posture/src/posture_relaxation.cpp
          posture/src/posture_fixed_step.cpp posture/src/posture_run.cpp
  PUBLIC vfbeam::solver_base vfbeam::core Eigen3::Eigen
  PRIVATE Boost::headers)

vfbeam_add_solver_library(coupled
  SOURCES coupled/src/coupled_model.cpp coupled/src/coupled_problem.cpp coupled/src/glottal_frame.cpp coupled/src/coupled_sweep.cpp
          coupled/src/coupled_batch.cpp
  PUBLIC vfbeam::beam vfbeam::posture vfbeam::continuation Threads::Threads)

# maps/src (docs/boundaries.md §6): the tracing's problem (plane_problem), its geometry
# (boundary_geometry), the coarse grid and its seeds (boundary_grid), the trace of one seed
# (boundary_seed_trace), the stitching of the curves (boundary_stitching), and the stages put
# together (boundary_tracing).
vfbeam_add_solver_library(maps
  SOURCES maps/src/plane_problem.cpp maps/src/boundary_geometry.cpp maps/src/boundary_grid.cpp
          maps/src/boundary_seed_trace.cpp maps/src/boundary_stitching.cpp maps/src/boundary_tracing.cpp
  PUBLIC vfbeam::coupled vfbeam::continuation)

vfbeam_add_solver_library(inverse
  SOURCES inverse/src/glottis_observation.cpp inverse/src/glottis_misfit.cpp inverse/src/glottis_fit.cpp
          inverse/src/identifiability.cpp inverse/src/coupled_local_fit.cpp inverse/src/posture_map.cpp
          inverse/src/drive_level_set.cpp inverse/src/drive_local_fit.cpp inverse/src/drive_search.cpp
          inverse/src/drive_intervals.cpp inverse/src/interval_end_check.cpp
  PUBLIC vfbeam::coupled
  PRIVATE Ceres::ceres Boost::headers Threads::Threads)

# Phonation (docs/phonation.md): the sample loop, the replay driver, whole runs and measures.
vfbeam_add_solver_library(phonation
  SOURCES phonation/src/phonation_step.cpp phonation/src/phonation_signals.cpp phonation/src/replay.cpp
          phonation/src/phonation_measures.cpp phonation/src/phonation_run.cpp phonation/src/phonation_threshold.cpp
          phonation/src/phonation_batch.cpp
  PUBLIC vfbeam::coupled Threads::Threads)
