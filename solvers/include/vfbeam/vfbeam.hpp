#pragma once
/// \file vfbeam.hpp
/// The whole public library in one include: the physics (vfbeam::core), the continuation
/// engine (vfbeam::continuation) and the solvers (vfbeam::solvers). Link vfbeam::solvers.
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

#include "vfbeam/continuation/engine.hpp"
#include "vfbeam/continuation/level_set.hpp"
#include "vfbeam/continuation/event.hpp"
#include "vfbeam/continuation/problem.hpp"

#include "vfbeam/solvers/beam_run.hpp"
#include "vfbeam/solvers/beam_solution.hpp"
#include "vfbeam/solvers/beam_solver.hpp"
#include "vfbeam/solvers/boundary_tracing.hpp"
#include "vfbeam/solvers/coupled_batch.hpp"
#include "vfbeam/solvers/coupled_branch.hpp"
#include "vfbeam/solvers/coupled_model.hpp"
#include "vfbeam/solvers/cubic.hpp"
#include "vfbeam/solvers/hermite_beam.hpp"
#include "vfbeam/solvers/parameter_file.hpp"
#include "vfbeam/solvers/posture_fixed_step.hpp"
#include "vfbeam/solvers/posture_relaxation.hpp"
#include "vfbeam/solvers/posture_run.hpp"
#include "vfbeam/solvers/posture_static_solver.hpp"
#include "vfbeam/solvers/result_table.hpp"
#include "vfbeam/solvers/shape_summary.hpp"
#include "vfbeam/solvers/solver_status.hpp"
