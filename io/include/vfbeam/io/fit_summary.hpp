#pragma once
/// \file fit_summary.hpp
/// The JSON summary of a fit (`vfbeam fit`, vfbeam.fit in Python).
#include <nlohmann/json.hpp>

#include "vfbeam/io/fit_json.hpp"
#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam {

/// {"status", "message", "solutions": [{"activations" {lca…ta}, "cost", "rms_m", "pattern",
/// "intervals" {muscle: [lo, hi]}, "interval_method", "linearised_intervals" {…}, "family" {muscle: [lo, hi]}, "starts", "at_bound" [muscles],
/// "identifiability" {…}, "band" {"x1_m", "x2_m", "sigma_m"}, "warnings", "posture" {…},
/// "beam" {…}}, …], "identifiability" {"singular_values", "directions" [{"weights" {…},
/// "singular_value", "half_width", "combination", "determination"}], "summary"} (the best
/// solution's; null without one), "free", "fixed", "bounds", "priors", "observation",
/// "coupling", "starts", "starts_converged", "evaluations", "sensitivity_evaluations",
/// "solve_seconds", "sensitivity_seconds", "seconds"}. Non-finite numbers are null.
nlohmann::json fit_summary_json(const CoupledSettings& settings, const GlottisObservation& observation,
                                const FitOptions& options, const FitResult& result);

}  // namespace vfbeam
