#pragma once
/// \file observation_json.hpp
/// The features file of `vfbeam fit --features` (and Python's `fit(features=…)`): observed shape
/// features, read from JSON into a GlottisObservation (solvers/inverse/glottis_observation.hpp).
/// Its keys are those the fit summary's "observation" reports (fit_json.hpp).
#include <string>

#include "vfbeam/solvers/inverse/glottis_observation.hpp"

namespace vfbeam {

/// The features of a JSON object into o: any of "pattern" (a name, or {"value": name,
/// "sigma": m}; without a sigma, o.noise_m), "posterior_gap", "max_gap" [m], "gap_area" [m²],
/// "glottic_angle_deg" [deg], "fold_length" [m], each {"value": v, "sigma": s}. Other keys are
/// refused (a misspelt feature must not be ignored). `source` names the input in messages (a
/// file, or "features"); throws InvalidInput. Values are checked by GlottisObservation::validate.
void read_features_json(const std::string& source, const std::string& text, GlottisObservation& o);

}  // namespace vfbeam
