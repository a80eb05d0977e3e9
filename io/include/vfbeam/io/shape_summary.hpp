#pragma once
/// \file shape_summary.hpp
/// The JSON summary of a coupled point solve (`vfbeam shape`).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vfbeam/io/coupled_json.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"

namespace vfbeam {

/// The beam run and the (static) posture run that the coupled settings make for load and
/// activations, as their summaries report them.
BeamRunInput beam_run_input(const CoupledSettings& settings, const BeamLoad& load);
PostureRunInput posture_run_input(const CoupledSettings& settings, const Activations& a);

/// {"status": …, "warnings": […], "posture": {…posture_summary_json…}, "beam":
/// {…beam_summary_json…, or null when the posture failed}}; the top-level warnings are the
/// solution's (posture, then beam), then `extra_warnings` (a front end's).
nlohmann::json shape_summary_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                                  const std::vector<std::string>& extra_warnings = {});

}  // namespace vfbeam
