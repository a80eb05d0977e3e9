add_library(vfbeam_solvers
  src/cubic.cpp
  src/solver_status.cpp
  src/sparse_ldlt.cpp
  src/banded_ldlt.cpp
  src/hermite_beam.cpp
  src/energy_ray.cpp
  src/beam_solver.cpp
  src/beam_solution.cpp
  src/discretisation_error.cpp
  src/posture_static_solver.cpp
  src/posture_relaxation.cpp
  src/posture_fixed_step.cpp
  src/coupled_model.cpp
  src/boundary_tracing.cpp
  src/coupled_branch.cpp
  src/observed_half_gap.cpp
  src/glottis_observation.cpp
  src/glottis_misfit.cpp
  src/glottis_fit.cpp
  src/identifiability.cpp
  src/fit_summary.cpp
  src/coupled_batch.cpp
  src/beam_run.cpp
  src/posture_run.cpp
  src/parameter_file.cpp
  src/result_table.cpp
  src/shape_summary.cpp
  # Phonation (docs/phonation.md): the sample loop, the replay driver, whole runs and measures.
  src/phonation/phonation_step.cpp
  src/phonation/phonation_signals.cpp
  src/phonation/replay.cpp
  src/phonation/phonation_measures.cpp
  src/phonation/phonation_run.cpp
  src/phonation/phonation_threshold.cpp
  src/phonation/phonation_batch.cpp
  src/phonation/phonation_summary.cpp
)
add_library(vfbeam::solvers ALIAS vfbeam_solvers)
target_include_directories(vfbeam_solvers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vfbeam_solvers
  PUBLIC vfbeam::core vfbeam::continuation Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE CHOLMOD::CHOLMOD Ceres::ceres Boost::headers $<BUILD_INTERFACE:vfbeam_project_options>)
