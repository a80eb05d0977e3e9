#pragma once
/// \file vfbeam.hpp
/// The whole public library in one include: the physics (vfbeam::core), the continuation
/// engine (vfbeam::continuation), the solvers (vfbeam/solvers/<subsystem>/) and the presentation
/// (vfbeam::io: JSON summaries, result tables, the parameter file). Link vfbeam::solvers.
#include "vfbeam/version.hpp"

#include "vfbeam/core/beam_parameters.hpp"
#include "vfbeam/core/errors.hpp"
#include "vfbeam/core/glottal_pattern.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/layer_law.hpp"
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/core/posture_parameters.hpp"
#include "vfbeam/core/section.hpp"
#include "vfbeam/core/small_deflection.hpp"
#include "vfbeam/core/warnings.hpp"

#include "vfbeam/core/phonation/aspiration_noise.hpp"
#include "vfbeam/core/phonation/body_cover_parameters.hpp"
#include "vfbeam/core/phonation/driving_pressures.hpp"
#include "vfbeam/core/phonation/glottal_flow.hpp"
#include "vfbeam/core/phonation/profile_glottis.hpp"
#include "vfbeam/core/phonation/tbcm_forces.hpp"
#include "vfbeam/core/phonation/tbcm_geometry.hpp"
#include "vfbeam/core/phonation/tbcm_state.hpp"
#include "vfbeam/core/phonation/tract_area_function.hpp"
#include "vfbeam/core/phonation/wave_reflection_tract.hpp"

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/continuation/level_set.hpp"
#include "vfbeam/continuation/event.hpp"
#include "vfbeam/continuation/problem.hpp"

#include "vfbeam/solvers/base/solver_status.hpp"

#include "vfbeam/solvers/beam/cubic.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"
#include "vfbeam/solvers/beam/banded_ldlt.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"
#include "vfbeam/solvers/beam/energy_ray.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/beam/beam_solution.hpp"
#include "vfbeam/solvers/beam/discretisation_error.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"

#include "vfbeam/solvers/posture/posture_static_solver.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"
#include "vfbeam/solvers/posture/posture_fixed_step.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/coupled/coupled_problem.hpp"
#include "vfbeam/solvers/coupled/glottal_frame.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"

#include "vfbeam/solvers/maps/boundary_tracing.hpp"

#include "vfbeam/solvers/inverse/glottis_observation.hpp"
#include "vfbeam/solvers/inverse/glottis_misfit.hpp"
#include "vfbeam/solvers/inverse/identifiability.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

#include "vfbeam/solvers/phonation/phonation_batch.hpp"
#include "vfbeam/solvers/phonation/phonation_measures.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"
#include "vfbeam/solvers/phonation/phonation_signals.hpp"
#include "vfbeam/solvers/phonation/phonation_step.hpp"
#include "vfbeam/solvers/phonation/phonation_threshold.hpp"
#include "vfbeam/solvers/phonation/replay.hpp"
#include "vfbeam/solvers/phonation/tts_integrator.hpp"

#include "vfbeam/io/result_table.hpp"
#include "vfbeam/io/parameter_file.hpp"
#include "vfbeam/io/beam_summary.hpp"
#include "vfbeam/io/posture_summary.hpp"
#include "vfbeam/io/shape_summary.hpp"
#include "vfbeam/io/fit_summary.hpp"
#include "vfbeam/io/observation_json.hpp"
#include "vfbeam/io/phonation_summary.hpp"
#include "vfbeam/io/option_names.hpp"
