#pragma once
/// \file posture_json.hpp
/// The JSON of the posture's inputs and outputs (nlohmann to_json, found by argument-dependent
/// lookup), written once for posture_summary_json, shape_summary_json, fit_summary_json,
/// `vfbeam phonate` and the Python layer; and the muscle-keyed objects they use. Keys as in
/// `vfbeam posture`'s JSON summary (README), flat like the beam's (beam_json.hpp).
#include <array>
#include <cstddef>

#include <nlohmann/json.hpp>

#include "vfbeam/solvers/posture/posture_run.hpp"

namespace vfbeam {

/// {"lca": v[0], "ia": v[1], "pca": v[2], "ct": v[3], "ta": v[4]} (kMuscleNames), each value
/// by its own to_json.
template <class T>
nlohmann::json muscle_object(const std::array<T, 5>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t k = 0; k < v.size(); ++k) j[kMuscleNames[k]] = v[k];
  return j;
}
/// The same for a value per muscle.
template <class T>
nlohmann::json muscle_object(const PerMuscle<T>& v) {
  return muscle_object(v.values);
}

/// {"lca", "ia", "pca", "ct", "ta"} [-].
void to_json(nlohmann::json& j, const Activations& a);
/// The outputs under posture_output_keys() ("strain", …, "length"), the columns of the CSV row;
/// strain_ct is not among them (posture_summary_json adds it).
void to_json(nlohmann::json& j, const PostureOutputs& o);
/// {"collision": "on"|"off", "collision_search": "original"|"closed-form"}.
void to_json(nlohmann::json& j, const PostureModelOptions& m);
/// The outputs' keys and {"status", "message", "strain_ct", "iterations", "residual_norm" [N],
/// "warnings"}. A PostureResult is one (t_final, which only the dynamic methods report, is
/// the summary's: posture_summary_json).
void to_json(nlohmann::json& j, const PostureStaticResult& r);
/// The model options' keys and {"set", "overrides": {key: value}, "method", "activations"}.
void to_json(nlohmann::json& j, const PostureOptions& in);

}  // namespace vfbeam
