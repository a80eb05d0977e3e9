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

/// The options of the beam run and of the (static) posture run that the coupled settings make
/// for load and activations, as their summaries report them.
BeamOptions beam_options(const CoupledSettings& settings, const BeamLoad& load);
PostureOptions posture_options(const CoupledSettings& settings, const Activations& a);
/// Deprecated: the names before the entry points' one convention (docs/layout.md, "Entry points").
[[deprecated("use beam_options")]] inline BeamOptions beam_run_input(const CoupledSettings& settings,
                                                                     const BeamLoad& load) {
  return beam_options(settings, load);
}
[[deprecated("use posture_options")]] inline PostureOptions posture_run_input(const CoupledSettings& settings,
                                                                              const Activations& a) {
  return posture_options(settings, a);
}

/// {"status": …, "warnings": […], "posture": {…posture_summary_json…}, "beam":
/// {…beam_summary_json…, or null when the posture failed}}; the top-level warnings are the
/// solution's (posture, then beam), then `extra_warnings` (a front end's).
nlohmann::json shape_summary_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                                  const std::vector<std::string>& extra_warnings = {});

}  // namespace vfbeam
