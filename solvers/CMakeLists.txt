add_library(vfbeam_solvers
  beam/src/cubic.cpp
  base/src/solver_status.cpp
  beam/src/sparse_ldlt.cpp
  beam/src/banded_ldlt.cpp
  beam/src/hermite_beam.cpp
  beam/src/energy_ray.cpp
  beam/src/beam_solver.cpp
  beam/src/beam_solution.cpp
  beam/src/discretisation_error.cpp
  posture/src/posture_static_solver.cpp
  posture/src/posture_relaxation.cpp
  posture/src/posture_fixed_step.cpp
  coupled/src/coupled_model.cpp
  maps/src/boundary_tracing.cpp
  coupled/src/coupled_branch.cpp
  coupled/src/observed_half_gap.cpp
  inverse/src/glottis_observation.cpp
  inverse/src/glottis_misfit.cpp
  inverse/src/glottis_fit.cpp
  inverse/src/identifiability.cpp
  ../io/src/fit_summary.cpp
  coupled/src/coupled_batch.cpp
  beam/src/beam_run.cpp
  posture/src/posture_run.cpp
  ../io/src/parameter_file.cpp
  ../io/src/result_table.cpp
  ../io/src/shape_summary.cpp
  ../io/src/beam_summary.cpp
  ../io/src/posture_summary.cpp
  # Phonation (docs/phonation.md): the sample loop, the replay driver, whole runs and measures.
  phonation/src/phonation_step.cpp
  phonation/src/phonation_signals.cpp
  phonation/src/replay.cpp
  phonation/src/phonation_measures.cpp
  phonation/src/phonation_run.cpp
  phonation/src/phonation_threshold.cpp
  phonation/src/phonation_batch.cpp
  phonation/src/phonation_summary.cpp
)
add_library(vfbeam::solvers ALIAS vfbeam_solvers)
target_include_directories(vfbeam_solvers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/base/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/beam/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/posture/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/coupled/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/maps/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/inverse/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/phonation/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/io/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/umbrella/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vfbeam_solvers
  PUBLIC vfbeam::core vfbeam::continuation Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE CHOLMOD::CHOLMOD Ceres::ceres Boost::headers $<BUILD_INTERFACE:vfbeam_project_options>)
